/**
 * A permutation of 8 points drawn as Appendix 3 writes it in cycles: the points 1…8 on a circle,
 * an arrow from each point to its image, each cycle in its own colour. Fixed points stand alone.
 */
import type { Permutation } from '../../core';
import { cycleNotation } from '../../core';
import { svgEl } from '../panel';

const SIZE = 240;
const R = 88;
const CYCLE_COLOURS = ['var(--z)', 'var(--x)', 'var(--green)', 'var(--purple)'];

/** Where point k (1…8) sits: clockwise from the top. */
const at = (k: number): [number, number] => {
  const a = ((k - 1) / 8) * 2 * Math.PI - Math.PI / 2;
  return [SIZE / 2 + R * Math.cos(a), SIZE / 2 + R * Math.sin(a)];
};

export interface PermutationDiagram {
  readonly element: SVGSVGElement;
  show(p: Permutation, name: string): void;
}

export function createPermutationDiagram(): PermutationDiagram {
  const svg = svgEl('svg', {
    viewBox: `0 0 ${SIZE} ${SIZE}`,
    class: 'permutation',
    role: 'img',
    'data-readout': 'permutation',
  });
  const defs = svgEl('defs');
  CYCLE_COLOURS.forEach((colour, i) => {
    const marker = svgEl('marker', {
      id: `pl-arrow-${i}`,
      viewBox: '0 0 10 10',
      refX: 9,
      refY: 5,
      markerWidth: 7,
      markerHeight: 7,
      orient: 'auto-start-reverse',
    });
    marker.append(svgEl('path', { d: 'M0,0L10,5L0,10z', fill: colour }));
    defs.append(marker);
  });
  const arrows = svgEl('g', { class: 'arrows' });
  const dots = svgEl('g', { class: 'dots' });
  for (let k = 1; k <= 8; k++) {
    const [x, y] = at(k);
    dots.append(svgEl('circle', { cx: x, cy: y, r: 12, class: 'dot' }));
    const t = svgEl('text', { x, y: y + 5, 'text-anchor': 'middle', class: 'dot-label' });
    t.textContent = String(k);
    dots.append(t);
  }
  svg.append(defs, arrows, dots);
  return {
    element: svg,
    show(p, name) {
      arrows.replaceChildren();
      const seen = new Set<number>();
      let cycle = 0;
      for (let k = 1; k <= 8; k++) {
        if (seen.has(k) || p[k - 1] === k) continue;
        for (let j = k; !seen.has(j); j = p[j - 1]!) {
          seen.add(j);
          const [x0, y0] = at(j);
          const [x1, y1] = at(p[j - 1]!);
          // A curve bowed towards the centre, stopping short of the dots.
          const mx = (x0 + x1) / 2;
          const my = (y0 + y1) / 2;
          const cx = mx + (SIZE / 2 - mx) * 0.45;
          const cy = my + (SIZE / 2 - my) * 0.45;
          const cut = (ax: number, ay: number, bx: number, by: number): [number, number] => {
            const len = Math.hypot(bx - ax, by - ay) || 1;
            return [ax + ((bx - ax) / len) * 14, ay + ((by - ay) / len) * 14];
          };
          const [sx, sy] = cut(x0, y0, cx, cy);
          const [ex, ey] = cut(x1, y1, cx, cy);
          arrows.append(
            svgEl('path', {
              d: `M${sx.toFixed(1)},${sy.toFixed(1)}Q${cx.toFixed(1)},${cy.toFixed(1)} ${ex.toFixed(1)},${ey.toFixed(1)}`,
              stroke: CYCLE_COLOURS[cycle % CYCLE_COLOURS.length]!,
              'marker-end': `url(#pl-arrow-${cycle % CYCLE_COLOURS.length})`,
              'data-from': j,
              'data-to': p[j - 1]!,
            }),
          );
        }
        cycle++;
      }
      const cycles = cycleNotation(p);
      svg.setAttribute(
        'aria-label',
        cycles === '()'
          ? `${name} as a permutation of the points 1 to 8: the identity, every point stays.`
          : `${name} as a permutation of the points 1 to 8, in cycles ${cycles}: ${[...cycles.matchAll(/\((\d+)\)/g)].map((m) => [...m[1]!].join(' to ')).join('; ')}, and back.`,
      );
    },
  };
}
