/**
 * "Under the pointer": the direction of the ray through the point of the picture under the
 * pointer (through the picture's own map) — its angle θ from the line of sight and azimuth φ —
 * and the radii r(θ) that Airy's projection (Eq 26) and linear perspective (tan θ) give it. It is not a live region: it
 * follows the pointer, and a screen reader is not told of every move.
 */
import type { Vec2 } from '../../core';
import { airyRadius, inverseProjection } from '../../core';
import type { LabState, LabStore } from '../../state';
import { renderMath } from '../../render/katex';
import { texNumber } from '../../render/tex';
import { h } from '../panel';
import { pictureAt } from './svg';
import { DEG } from '../../core/units';

export interface HoverReadout {
  readonly element: HTMLElement;
  draw(): void;
  destroy(): void;
}

export function createHoverReadout(svg: SVGSVGElement, store: LabStore): HoverReadout {
  const st = (): LabState => store.state;
  const idle = h(
    'p',
    { class: 'readout-text' },
    'Point at the picture to read the direction of the ray through that point.',
  );
  const out = h('div', { class: 'math', 'data-readout': 'hover' });
  const element = h('section', { class: 'readout' }, h('h3', {}, 'Under the pointer'), idle, out);
  let pointer: Vec2 | null = null;

  const draw = (): void => {
    const s = st();
    idle.hidden = pointer !== null;
    out.hidden = pointer === null;
    if (!pointer) return;
    const [u, v] = pointer;
    // The direction the picture's map shows there (its inverse), as θ from the line of sight
    // and azimuth φ whatever the map.
    const dir = inverseProjection(s.projection, [u, v], s.d, s.balance * DEG);
    if (!dir) {
      renderMath(out, [
        `(u, v) = (${texNumber(u, 3)},\\ ${texNumber(v, 3)}):\\ \\text{beyond the map’s edge}`,
      ]);
      return;
    }
    const theta = Math.acos(Math.max(-1, Math.min(1, dir[2])));
    const phi = Math.atan2(dir[1], dir[0]);
    const linearR =
      theta < Math.PI / 2
        ? `\\tan\\theta = ${texNumber(Math.tan(theta), 4)}`
        : '\\tan\\theta = \\infty\\ (\\theta \\ge 90^\\circ)';
    const parts = [
      `(u, v) = (${texNumber(u, 3)},\\ ${texNumber(v, 3)})`,
      `\\theta = ${texNumber(theta / DEG, 2)}^\\circ,\\ \\phi = ${texNumber(phi / DEG, 1)}^\\circ`,
      `r_{\\text{Airy}}(\\theta) = ${texNumber(theta < Math.PI ? airyRadius(Math.min(theta, Math.PI - 1e-9), s.balance * DEG) : Infinity, 4)}`,
      linearR,
    ];
    renderMath(out, [
      parts.join(';\\quad '),
      `\\begin{gathered} ${parts.slice(0, 2).join(';\\quad ')} \\\\ ${parts.slice(2).join(';\\quad ')} \\end{gathered}`,
      `\\begin{gathered} ${parts.join(' \\\\ ')} \\end{gathered}`,
    ]);
  };

  const move = (e: PointerEvent): void => {
    pointer = pictureAt(svg, st(), e);
    store.setHover((e.target as Element).getAttribute('data-corner'));
    draw();
  };
  const leave = (e: PointerEvent): void => {
    // A finger lifted: what it tapped stays shown until the next tap (a finger cannot hover).
    if (e.pointerType === 'touch') return;
    pointer = null;
    store.setHover(null);
    draw();
  };
  const tap = (e: PointerEvent): void => {
    if (e.pointerType === 'touch') move(e);
  };
  svg.addEventListener('pointermove', move);
  svg.addEventListener('pointerdown', tap);
  svg.addEventListener('pointerleave', leave);
  return {
    element,
    draw,
    destroy() {
      svg.removeEventListener('pointermove', move);
      svg.removeEventListener('pointerdown', tap);
      svg.removeEventListener('pointerleave', leave);
    },
  };
}
