/**
 * The rotation's readouts, typeset live with KaTeX (§3.2–3.4): the matrix and its factors,
 * every Euler solution, the axis as the eigenvector of eigenvalue 1 with the angle from the
 * trace, and the quaternion with Eq 21b applied to the t's face normal. Where the printed
 * article differs from the mathematics (notes 3, 4, 6), a note says so beside the result.
 */
import type { Mat3 } from '../../core';
import { eulerFactors, quatRotate } from '../../core';
import type { LabState } from '../../state';
import type { Derived } from '../../state';
import { renderMath } from '../../render/katex';
import { texDegrees, texMatrix, texNumber, texTuple } from '../../render/tex';
import { h } from '../panel';

const DEG = Math.PI / 180;
const AXIS_TEX: Record<string, string> = { X: 'x', Y: 'y', Z: 'z' };
const BODY_TEX: Record<string, string> = { X: 'u', Y: 'v', Z: 'w' };

/** An angle with only the decimals it needs (18°, 22.5°), at most `digits`. */
function shortDegrees(deg: number, digits: number): string {
  const v = Number(deg.toFixed(digits));
  return `${v === 0 ? '0' : String(v)}^\\circ`;
}

export interface Readouts {
  readonly element: HTMLElement;
  update(state: LabState, derived: Derived, digits: number): void;
}

function block(name: string, title: string, note?: string): { el: HTMLElement; math: HTMLElement } {
  const math = h('div', { class: 'math', 'data-readout': name, 'aria-live': 'polite' });
  const el = h('section', { class: 'readout' }, h('h3', {}, title), math);
  if (note) el.append(h('p', { class: 'erratum' }, note));
  return { el, math };
}

export function createReadouts(): Readouts {
  const matrix = block(
    'matrix',
    'The matrix (§3.2, Eq 8)',
    "Its columns are the t's own axes u, v, w written in global coordinates. §3.2 of the article says rows; rows are the passive reading, in which the frame turns and the object stays (note 6).",
  );
  const euler = block('euler', 'Every Euler solution of this matrix (§3.2.1, Eq 11–12)');
  const axis = block(
    'axis',
    'Axis and angle (§3.2.1, §3.3)',
    'The axis is (c₃₂ − c₂₃, c₁₃ − c₃₁, c₂₁ − c₁₂)/(2 sin θ). The general eigenvector printed after Eq 8 does not give it: for Eq 9 it evaluates to (0.353, 0.720, 0.598), while the axis the article then reports, (0.475, 0.357, 0.805), is right (note 4).',
  );
  const quat = block(
    'quat',
    'Quaternion (§3.4, Eq 19, 21b)',
    'Hamilton’s rules are ij = k, jk = i, ki = j, as in Appendix 3; the printed Eq 18 has ij = −k, which contradicts ijk = −1 beside it (note 3).',
  );
  const element = h('div', { class: 'readouts' }, matrix.el, euler.el, axis.el, quat.el);
  return {
    element,
    update(state, derived, digits) {
      const angles = state.angles;
      const order = state.order;
      const rad: [number, number, number] = [angles[0] * DEG, angles[1] * DEG, angles[2] * DEG];
      const factors = eulerFactors(rad, order);
      const names = [0, 1, 2].map(
        (i) => `R_{${AXIS_TEX[order[i]!]}}(${shortDegrees(angles[i]!, digits)})`,
      );
      // Extrinsic M = R3·R2·R1; intrinsic M = R1·R2·R3 (§3.2.2: same matrices, reverse order).
      const seq = state.frame === 'extrinsic' ? [2, 1, 0] : [0, 1, 2];
      const m: Mat3 = derived.matrix;
      renderMath(
        matrix.math,
        `\\begin{aligned} \\mathbf{M} &= ${seq.map((i) => names[i]).join('\\,')} \\\\ &= ${seq
          .map((i) => texMatrix(factors[i]!, digits))
          .join('')} \\\\ &= ${texMatrix(m, digits)} \\end{aligned}`,
        { display: true },
      );
      const sols = derived.euler.solutions;
      const letter = (i: number) =>
        state.frame === 'extrinsic' ? AXIS_TEX[order[i]!] : BODY_TEX[order[i]!];
      const eulerTex = sols
        .map(
          (s, k) =>
            `\\text{${k + 1}:}\\ ${[0, 1, 2].map((i) => `${letter(i)}\\!:\\,${texDegrees(s[i]!, digits)}`).join(',\\ ')}`,
        )
        .join(' \\\\ ');
      renderMath(
        euler.math,
        `\\begin{array}{l} ${eulerTex}${derived.euler.gimbalLock ? ' \\\\ \\text{gimbal lock: a one-parameter family;} \\\\ \\text{the third angle is set to }0^\\circ' : ''} \\end{array}`,
        { display: true },
      );
      const u = derived.axisAngle.axis;
      const n = Math.hypot(...u);
      const unit = u.map((x) => x / n);
      const trace = m[0][0] + m[1][1] + m[2][2];
      renderMath(
        axis.math,
        `\\begin{gathered} \\mathbf{M}\\mathbf{u} = \\mathbf{u},\\ \\mathbf{u} = ${derived.axisAngle.angle === 0 && trace > 3 - 1e-12 ? '\\text{any axis (no turn)}' : texTuple(unit, digits)} \\\\ \\operatorname{tr}\\mathbf{M} = ${texNumber(
          trace,
          digits + 2,
        )} = 1 + 2\\cos\\theta \\Rightarrow \\theta = ${texDegrees(Math.acos(Math.max(-1, Math.min(1, (trace - 1) / 2))) / DEG, digits)} \\end{gathered}`,
        { display: true },
      );
      const q = derived.quat;
      const face = quatRotate(q, [0, 0, 1]);
      renderMath(
        quat.math,
        `\\begin{gathered} q = \\left(\\cos\\tfrac{\\psi}{2},\\ \\sin\\tfrac{\\psi}{2}\\,\\mathbf{u}\\right) = ${texTuple(q, digits)} \\\\ q\\,(0, 0, 0, 1)\\,q^{*} = \\left(0,\\ ${face.map((x) => texNumber(x, digits)).join(',\\ ')}\\right) \\end{gathered}`,
        { display: true },
      );
    },
  };
}
