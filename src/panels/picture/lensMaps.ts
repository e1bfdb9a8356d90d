/**
 * Which lens makes which map (§1, issue 29): a folded figure of the image radius r against the
 * angle θ from the lens's axis, r in units of the focal length, for the lenses that draw the
 * picture sphere's azimuthal maps: rectilinear (linear perspective, tan θ), stereographic
 * (2 tan θ/2), equidistant fisheyes (θ), equisolid-angle fisheyes (Lambert's equal-area,
 * 2 sin θ/2) and orthographic (sin θ). Built when first opened.
 */
import type { AzimuthalProjection } from '../../core';
import { projectionRadius } from '../../core';
import { h, svgEl } from '../panel';
import { MAP_WORDS } from '../mapNames';

/** Each lens: its map, name, colour, and where along its curve (θ, degrees) its name sits, and which side. */
const LENSES: readonly (readonly [
  Exclude<AzimuthalProjection, 'airy'>,
  string,
  string,
  number,
  'left' | 'right' | 'below',
])[] = [
  ['linear', 'rectilinear', '#d1432f', 62, 'left'],
  ['stereographic', 'stereographic', '#7b3fb5', 105, 'left'],
  ['equidistant', 'equidistant fisheye', '#2f6fd6', 140, 'left'],
  ['equal-area', 'equisolid fisheye', '#1e8449', 150, 'below'],
  ['orthographic', 'orthographic fisheye', '#b8860b', 90, 'right'],
];

export function createLensMaps(): HTMLElement {
  const details = h(
    'details',
    { class: 'figures lens-maps', 'data-section': 'lens-maps' },
    h('summary', {}, 'Which lens makes which map (§1)'),
  );
  const build = (): void => {
    const [W, H, L, B] = [440, 260, 40, 30];
    const X = (t: number): number => L + (t / Math.PI) * (W - L - 24);
    const Y = (r: number): number => H - B - (r / 3.2) * (H - B - 10);
    const svg = svgEl('svg', {
      viewBox: `0 0 ${W} ${H}`,
      class: 'lens-maps-plot',
      role: 'img',
      'aria-label':
        'The image radius r against the angle θ from the axis for five lenses: rectilinear tan θ runs off at 90°, stereographic 2 tan θ/2 rises steadily, equidistant θ is a straight line, equisolid 2 sin θ/2 and orthographic sin θ bend over.',
    });
    svg.append(
      svgEl('path', { d: `M${L},10V${H - B}H${W - 24}`, class: 'axis' }),
      ...[0, 45, 90, 135, 180].map((deg) => {
        const t = svgEl('text', {
          x: X((deg * Math.PI) / 180),
          y: H - 10,
          'text-anchor': 'middle',
        });
        t.textContent = `${deg}°`;
        return t;
      }),
      ...[0, 1, 2, 3].map((r) => {
        const t = svgEl('text', { x: L - 6, y: Y(r) + 4, 'text-anchor': 'end' });
        t.textContent = String(r);
        return t;
      }),
    );
    for (const [kind, name, colour, at, side] of LENSES) {
      const pts: string[] = [];
      for (let i = 0; i <= 180; i++) {
        const t = (i / 180) * Math.PI;
        let r: number;
        try {
          r = projectionRadius(kind, t);
        } catch (e) {
          if (e instanceof RangeError) break; // beyond the map's edge
          throw e;
        }
        if (r > 3.2) break;
        pts.push(`${pts.length ? 'L' : 'M'}${X(t).toFixed(1)},${Y(r).toFixed(1)}`);
      }
      svg.append(
        svgEl('path', { d: pts.join(''), stroke: colour, class: 'curve', 'data-lens': kind }),
      );
      const t = (at * Math.PI) / 180;
      const [x, y] = [X(t), Y(projectionRadius(kind, t))];
      const label = svgEl('text', {
        class: 'curve-label',
        fill: colour,
        x: side === 'left' ? x - 6 : side === 'right' ? x + 6 : x,
        y: side === 'below' ? y + 16 : y,
        'text-anchor': side === 'left' ? 'end' : side === 'right' ? 'start' : 'middle',
      });
      label.textContent = name;
      svg.append(label);
    }
    details.append(
      h(
        'p',
        { class: 'readout-text' },
        'A lens is a map of the sphere of directions around its centre: it puts the ray at angle θ from its axis at distance r(θ) from the picture’s centre, r in units of its focal length. An ordinary rectilinear lens is linear perspective (r = tan θ, and straight lines stay straight, but nothing near 90° fits); fisheye lenses are the other azimuthal maps: most are equidistant (r = θ), some equisolid-angle (Lambert’s equal-area, 2 sin θ/2), stereographic (2 tan θ/2) or orthographic (sin θ). The camera panel’s k₁ is a small departure from the first.',
      ),
      svg,
      h(
        'p',
        { class: 'hint' },
        `Choose one in “Map of the sphere” above to see the scene through it: ${LENSES.map(([k]) => MAP_WORDS[k].name).join(', ')}.`,
      ),
    );
  };
  details.addEventListener('toggle', () => {
    if (details.open && details.childElementCount === 1) build();
  });
  return details;
}
