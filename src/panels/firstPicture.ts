/**
 * A light picture of a panel's first state, shown in its placeholder before three.js and KaTeX
 * arrive (placeholder.ts): the t as the rotation view first shows it, the gimbal's rings, the
 * boxes of Fig 6 in the picture, Airy's r(θ) and so on, as a few SVG paths. The pictures are
 * drawn at build time from the core and the default state by `npm run first-pictures`
 * (scripts/drawFirstPictures.ts) into `firstPictures/<kind>.ts`; a unit test keeps them in step
 * with what the core draws now. Each is a chunk of its own, fetched only for the kinds on the
 * page, so a page of one panel pays for one picture.
 */
import { svgEl } from './panel';

/** Presentation attributes (no `style`: a host's CSP may forbid inline styles). */
export interface FirstPictureStyle {
  readonly fill?: string;
  readonly stroke?: string;
  /** Stroke width, view-box units. */
  readonly width?: number;
  readonly opacity?: number;
  readonly dash?: string;
  /** For labels: font size (view-box units) and whether italic (a variable's letter). */
  readonly size?: number;
  readonly italic?: boolean;
}

export interface FirstPicture {
  /** The view box: 0 0 width height. */
  readonly width: number;
  readonly height: number;
  /** Drawn as a 3-D view's box (`view`) or as an SVG figure's sheet (`sheet`). */
  readonly frame: 'view' | 'sheet';
  /** What it shows, in words: its accessible name. */
  readonly label: string;
  readonly styles: readonly FirstPictureStyle[];
  /** Back to front: the index of the style, and the path's data. */
  readonly paths: readonly (readonly [number, string])[];
  /** Drawn over the paths: style, text, and the middle of the text. */
  readonly labels: readonly (readonly [number, string, number, number])[];
}

/** The ink of a picture's neutral lines and letters: the panel's own text colour. */
export const INK = 'currentColor';

/** What the placeholder knows of a kind's picture before it is loaded: its frame and shape. */
export interface FirstPictureEntry {
  readonly frame: FirstPicture['frame'];
  /** 8 : 5 (Airy's plot) rather than 4 : 3 (the views and pictures). */
  readonly wide?: boolean;
  readonly load: () => Promise<FirstPicture>;
}

/** Each kind's picture, loaded when a placeholder of that kind nears the screen. */
export const FIRST_PICTURES: Readonly<Record<string, FirstPictureEntry>> = {
  rotation: {
    frame: 'view',
    load: () => import('./firstPictures/rotation').then((m) => m.default),
  },
  q8: { frame: 'view', load: () => import('./firstPictures/rotation').then((m) => m.default) },
  gimbal: { frame: 'view', load: () => import('./firstPictures/gimbal').then((m) => m.default) },
  compose: { frame: 'view', load: () => import('./firstPictures/compose').then((m) => m.default) },
  scene: { frame: 'view', load: () => import('./firstPictures/scene').then((m) => m.default) },
  picture: { frame: 'sheet', load: () => import('./firstPictures/picture').then((m) => m.default) },
  camera: { frame: 'sheet', load: () => import('./firstPictures/camera').then((m) => m.default) },
  airy: {
    frame: 'sheet',
    wide: true,
    load: () => import('./firstPictures/airy').then((m) => m.default),
  },
  projective: {
    frame: 'sheet',
    load: () => import('./firstPictures/projective').then((m) => m.default),
  },
};

function attrs(style: FirstPictureStyle | undefined, label: boolean): Record<string, string> {
  const a: Record<string, string> = {};
  if (!style) return a;
  a.fill = style.fill ?? (label ? INK : 'none');
  if (style.stroke) a.stroke = style.stroke;
  if (style.width !== undefined) a['stroke-width'] = String(style.width);
  if (style.opacity !== undefined) a.opacity = String(style.opacity);
  if (style.dash) a['stroke-dasharray'] = style.dash;
  if (style.size !== undefined) a['font-size'] = String(style.size);
  if (style.italic) a['font-style'] = 'italic';
  return a;
}

/** The picture as an SVG element, sized by its box in the placeholder (styles.css). */
export function firstPictureElement(picture: FirstPicture): SVGSVGElement {
  const svg = svgEl('svg', {
    viewBox: `0 0 ${picture.width} ${picture.height}`,
    class: 'first-picture',
    role: 'img',
    'aria-label': `${picture.label} (a sketch while the panel loads)`,
  });
  for (const [i, d] of picture.paths)
    svg.append(svgEl('path', { d, ...attrs(picture.styles[i], false) }));
  for (const [i, text, x, y] of picture.labels) {
    const el = svgEl('text', { x, y, ...attrs(picture.styles[i], true) });
    el.textContent = text;
    svg.append(el);
  }
  return svg;
}
