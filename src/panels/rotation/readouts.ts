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

/** A titled readout: a formula, a line of plain text that wraps (said only when there is something to say), and an erratum. */
function block(
  name: string,
  title: string,
  note?: string,
): { el: HTMLElement; math: HTMLElement; say: (text: string) => void } {
  const math = h('div', { class: 'math', 'data-readout': name });
  const words = h('p', { class: 'readout-text', 'data-readout-text': name });
  const el = h('section', { class: 'readout' }, h('h3', {}, title), math, words);
  if (note) el.append(h('p', { class: 'erratum' }, note));
  return {
    el,
    math,
    say: (text) => {
      if (words.textContent !== text) words.textContent = text;
    },
  };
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
      const product = seq.map((i) => texMatrix(factors[i]!, digits));
      renderMath(
        matrix.math,
        [
          `\\begin{aligned} \\mathbf{M} &= ${seq.map((i) => names[i]).join('\\,')} \\\\ &= ${product.join('')} \\\\ &= ${texMatrix(m, digits)} \\end{aligned}`,
          // Narrow: the product stacked, one factor a row.
          `\\begin{aligned} \\mathbf{M} &= ${seq.map((i) => names[i]).join('\\,')} \\\\ &= ${product.join(' \\\\ &\\quad\\cdot ')} \\\\ &= ${texMatrix(m, digits)} \\end{aligned}`,
        ],
        { display: true },
      );
      const sols = derived.euler.solutions;
      const letter = (i: number) =>
        state.frame === 'extrinsic' ? AXIS_TEX[order[i]!] : BODY_TEX[order[i]!];
      const angle = (sol: readonly number[], i: number) =>
        `${letter(i)}\\!:\\,${texDegrees(sol[i]!, digits)}`;
      const line = (sol: readonly number[], k: number, sep: string) =>
        `${k + 1}\\!:\\ ${[0, 1, 2].map((i) => angle(sol, i)).join(sep)}`;
      renderMath(
        euler.math,
        [
          `\\begin{array}{l} ${sols.map((sol, k) => line(sol, k, ',\\ ')).join(' \\\\ ')} \\end{array}`,
          // Narrow: each solution's angles one under another.
          `\\begin{array}{l} ${sols.map((sol, k) => line(sol, k, ' \\\\ \\phantom{1\\!:\\ }')).join(' \\\\[4pt] ')} \\end{array}`,
        ],
        { display: true },
      );
      euler.say(
        derived.euler.gimbalLock
          ? 'Gimbal lock: the solutions form a one-parameter family; the third angle is set to 0°.'
          : '',
      );
      const u = derived.axisAngle.axis;
      const n = Math.hypot(...u);
      const unit = u.map((x) => x / n);
      const trace = m[0][0] + m[1][1] + m[2][2];
      const axisTex =
        derived.axisAngle.angle === 0 && trace > 3 - 1e-12
          ? '\\text{any axis (no turn)}'
          : texTuple(unit, digits);
      const traceTex = `\\operatorname{tr}\\mathbf{M} = ${texNumber(trace, digits + 2)} = 1 + 2\\cos\\theta`;
      const thetaTex = `\\theta = ${texDegrees(Math.acos(Math.max(-1, Math.min(1, (trace - 1) / 2))) / DEG, digits)}`;
      renderMath(
        axis.math,
        [
          `\\begin{gathered} \\mathbf{M}\\mathbf{u} = \\mathbf{u},\\ \\mathbf{u} = ${axisTex} \\\\ ${traceTex} \\Rightarrow ${thetaTex} \\end{gathered}`,
          `\\begin{gathered} \\mathbf{M}\\mathbf{u} = \\mathbf{u} \\\\ \\mathbf{u} = ${axisTex} \\\\ ${traceTex} \\\\ \\Rightarrow ${thetaTex} \\end{gathered}`,
        ],
        { display: true },
      );
      const q = derived.quat;
      const face = quatRotate(q, [0, 0, 1]);
      const def = `q = \\left(\\cos\\tfrac{\\psi}{2},\\ \\sin\\tfrac{\\psi}{2}\\,\\mathbf{u}\\right)`;
      const turned = `\\left(0,\\ ${face.map((x) => texNumber(x, digits)).join(',\\ ')}\\right)`;
      renderMath(
        quat.math,
        [
          `\\begin{gathered} ${def} = ${texTuple(q, digits)} \\\\ q\\,(0, 0, 0, 1)\\,q^{*} = ${turned} \\end{gathered}`,
          `\\begin{aligned} ${def.replace('q =', 'q &=')} \\\\ &= ${texTuple(q, digits)} \\\\ q\\,(0, 0, 0, 1)\\,q^{*} &= ${turned} \\end{aligned}`,
          `\\begin{aligned} ${def.replace('q =', 'q &=')} \\\\ &= ${texTuple(q, digits)} \\\\ q\\,(0, 0, 0, 1)\\,q^{*} \\\\ &= ${turned} \\end{aligned}`,
        ],
        { display: true },
      );
    },
  };
}
