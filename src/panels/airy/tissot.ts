/**
 * Tissot indicatrices (§4): small circles of equal angular size on the sphere of directions,
 * drawn through linear perspective or Airy's projection — how each stretches shapes away from
 * the centre.
 */
import type { Vec3 } from '../../core';
import { airyRadius, projectAiry, projectLinear } from '../../core';
import type { LabState } from '../../state';
import { textNumber } from '../../render/tex';
import { h, svgEl } from '../panel';
import { DEG } from '../../core/units';

/** Draws Tissot indicatrices through one projection: small circles of angular radius 4°. */
export function drawTissot(target: HTMLElement, kind: 'linear' | 'airy', s: LabState): void {
  const half = Math.min(s.fov / 2, 179) * DEG;
  const limit = kind === 'linear' ? Math.min(half, 75 * DEG) : half;
  const radius = 4 * DEG;
  const beta = s.balance * DEG;
  const project = (v: Vec3): [number, number] | null =>
    kind === 'linear' ? projectLinear(v) : projectAiry(v, beta);
  const rMax =
    kind === 'linear' ? Math.tan(limit) : airyRadius(Math.min(limit, Math.PI - 1e-3), beta);
  const size = 240;
  const k = (size / 2 - 8) / Math.max(rMax, 1e-6);
  const parts: SVGElement[] = [];
  const dir = (theta: number, phi: number): Vec3 => [
    Math.sin(theta) * Math.cos(phi),
    Math.sin(theta) * Math.sin(phi),
    Math.cos(theta),
  ];
  for (let theta = 0; theta <= limit + 1e-9; theta += 15 * DEG) {
    const phis = theta === 0 ? [0] : Array.from({ length: 12 }, (_, i) => (i * Math.PI) / 6);
    for (const phi of phis) {
      const c = dir(theta, phi);
      // Two directions perpendicular to c, to trace a small circle around it.
      const e1: Vec3 =
        theta === 0
          ? [1, 0, 0]
          : [Math.cos(theta) * Math.cos(phi), Math.cos(theta) * Math.sin(phi), -Math.sin(theta)];
      const e2: Vec3 = [-Math.sin(phi), Math.cos(phi), 0];
      const pts: string[] = [];
      for (let i = 0; i <= 32; i++) {
        const a = (i / 32) * 2 * Math.PI;
        const v: Vec3 = [0, 1, 2].map(
          (j) =>
            Math.cos(radius) * c[j]! +
            Math.sin(radius) * (Math.cos(a) * e1[j]! + Math.sin(a) * e2[j]!),
        ) as unknown as Vec3;
        const p = project(v);
        if (!p) break;
        pts.push(`${(size / 2 + p[0] * k).toFixed(1)},${(size / 2 - p[1] * k).toFixed(1)}`);
      }
      if (pts.length > 2) parts.push(svgEl('polygon', { points: pts.join(' ') }));
    }
  }
  // Built as nodes, not markup: a host that enforces Trusted Types refuses innerHTML.
  const svg = svgEl('svg', {
    viewBox: `0 0 ${size} ${size}`,
    role: 'img',
    'aria-label': `Tissot indicatrices, ${kind === 'linear' ? 'linear perspective' : 'Airy’s projection'}`,
  });
  if (kind !== 'linear')
    svg.append(
      svgEl('circle', { cx: size / 2, cy: size / 2, r: (rMax * k).toFixed(1), class: 'rim' }),
    );
  const ellipses = svgEl('g', { class: 'ellipses' });
  ellipses.append(...parts);
  svg.append(ellipses);
  const hint = h(
    'p',
    { class: 'hint' },
    `${kind === 'linear' ? 'linear' : 'Airy'}, out to ${textNumber(limit / DEG, 0)}°`,
  );
  target.replaceChildren(svg, hint);
}
