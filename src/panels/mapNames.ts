/**
 * The picture's maps of the sphere of directions (§1, §4) in words: a short name for a control,
 * what the map keeps, and the lens that draws it (a camera that met the family in the flesh).
 */
import type { PictureProjection } from '../core';

export interface MapWords {
  /** For a control: "Stereographic". */
  readonly name: string;
  /** For a sentence: "the stereographic map". */
  readonly inSentence: string;
  /** What it keeps, or how it is made. */
  readonly keeps: string;
  /** The lens or camera that draws it, as a phrase ("In a camera: …"). */
  readonly lens: string;
}

export const MAP_WORDS: Readonly<Record<PictureProjection, MapWords>> = {
  linear: {
    name: 'Linear (Eq 1)',
    inSentence: 'linear perspective',
    keeps: 'straight lines straight (the gnomonic map, r = tan θ)',
    lens: 'an ordinary rectilinear lens',
  },
  airy: {
    name: 'Airy (Eq 26)',
    inSentence: 'Airy’s projection',
    keeps: 'the least total misrepresentation (Eq 22–26)',
    lens: 'none; it is a painter’s or a cartographer’s choice',
  },
  stereographic: {
    name: 'Stereographic',
    inSentence: 'the stereographic map',
    keeps: 'angles and small circles (conformal, r = 2 tan(θ/2))',
    lens: 'a stereographic fisheye',
  },
  equidistant: {
    name: 'Equidistant',
    inSentence: 'the equidistant map',
    keeps: 'distances from the centre (r = θ)',
    lens: 'most fisheye lenses (“equidistant”, r = f·θ)',
  },
  'equal-area': {
    name: 'Equal-area (Lambert)',
    inSentence: 'Lambert’s equal-area map',
    keeps: 'areas (r = 2 sin(θ/2))',
    lens: 'an equisolid-angle fisheye',
  },
  orthographic: {
    name: 'Orthographic',
    inSentence: 'the orthographic map',
    keeps: 'nothing in particular: the sphere seen from far away (r = sin θ)',
    lens: 'an orthographic fisheye (or, nearly, a mirror ball seen from afar)',
  },
  equirectangular: {
    name: 'Equirectangular panorama',
    inSentence: 'the equirectangular panorama',
    keeps: 'azimuth and elevation as plain coordinates (u = λ, v = ϕ)',
    lens: 'a 360° camera, its fisheye images stitched',
  },
  mercator: {
    name: 'Mercator panorama',
    inSentence: 'the Mercator panorama',
    keeps: 'angles (conformal, v = ln tan(45° + ϕ/2))',
    lens: 'none directly; panorama software makes it from a turning camera’s frames',
  },
  pannini: {
    name: 'Pannini (vedutismo)',
    inSentence: 'the Pannini view',
    keeps: 'verticals and lines through the centre straight',
    lens: 'none; the vedutisti painted it, and panorama software draws it',
  },
};
