/**
 * Fig 8 (§2.2, W5): drawing the ellipse of a horizontal circle straight ahead, step by step.
 */
import { svgEl } from './svg';

/**
 * What each step of Fig 8's construction does, in words, for the caption under the picture
 * (§2.2's four panels A–D, and the centre's offset).
 */
export const FIG8_CAPTIONS: readonly string[] = [
  'Fig 8, step by step: press ▶ to build the ellipse of a circle lying flat straight ahead as §2.2 does.',
  'Step 1 (panel A, the side view): the circle’s nearest and farthest points project to v = y₀d/(z₀ − r) and v = y₀d/(z₀ + r). Midway between those two lines runs the major axis, through the ellipse’s centre E.',
  'Step 2 (panel B, the view from above): the square around the circle projects to a trapezium, whose four sides touch the ellipse.',
  'Step 3 (panel B): the tangents from the eye to the circle meet the picture at ±a, a = rd/√(z₀² − r²): the ends of the major axis, either side of E.',
  'Step 4 (panel D): vertical guides through ±a, and the ellipse they touch, with semi-axes a and b = r|y₀|d/(z₀² − r²).',
  'Step 5: the trapezium’s diagonals cross at C′, the image of the circle’s centre. It is not E: C′ lies δ = −r²y₀d/(z₀(z₀² − r²)) from E, nearer the horizon.',
];

/** Fig 8's construction, revealed step by step, for the horizontal circle straight ahead. */
export function drawFig8(
  g: SVGGElement,
  e: { a: number; b: number; c: number; delta: number },
  r: number,
  y0: number,
  z0: number,
  d: number,
  X: (u: number) => number,
  Y: (v: number) => number,
  step: number,
): void {
  if (step === 0) return;
  const layer = svgEl('g', { class: 'fig8', 'data-fig8-step': step });
  const line = (u0: number, v0: number, u1: number, v1: number, cls = 'construction') =>
    layer.append(svgEl('line', { x1: X(u0), y1: Y(v0), x2: X(u1), y2: Y(v1), class: cls }));
  const near = (y0 * d) / (z0 - r);
  const far = (y0 * d) / (z0 + r);
  const wide = Math.max(e.a * 2, 0.5);
  // 1: the images of the nearest and farthest points, and the line midway: the major axis.
  line(-wide, near, wide, near);
  line(-wide, far, wide, far);
  line(-wide, e.c, wide, e.c, 'construction major');
  if (step >= 2) {
    // 2: the trapezium, the image of the enclosing square.
    const corners = [
      [-r, z0 - r],
      [r, z0 - r],
      [r, z0 + r],
      [-r, z0 + r],
    ].map(([x, z]) => [(x! * d) / z!, (y0 * d) / z!] as const);
    for (let i = 0; i < 4; i++)
      line(
        corners[i]![0],
        corners[i]![1],
        corners[(i + 1) % 4]![0],
        corners[(i + 1) % 4]![1],
        'construction trapezium',
      );
    if (step >= 5) {
      line(corners[0]![0], corners[0]![1], corners[2]![0], corners[2]![1], 'construction');
      line(corners[1]![0], corners[1]![1], corners[3]![0], corners[3]![1], 'construction');
    }
  }
  if (step >= 3) {
    // 3: the tangents from the eye give the semi-axis a either side of E.
    for (const s of [-1, 1])
      layer.append(svgEl('circle', { cx: X(s * e.a), cy: Y(e.c), r: 4, class: 'fig8-point' }));
  }
  if (step >= 4) {
    // 4: the ellipse itself.
    layer.append(
      svgEl('ellipse', {
        cx: X(0),
        cy: Y(e.c),
        rx: Math.abs(X(e.a) - X(0)),
        ry: Math.abs(Y(e.c + e.b) - Y(e.c)),
        class: 'fig8-ellipse',
      }),
    );
  }
  g.append(layer);
}
