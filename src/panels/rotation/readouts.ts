/**
 * The rotation's readouts, typeset live with KaTeX (§3.2–3.4): the matrix and its factors,
 * every Euler solution, the axis as the eigenvector of eigenvalue 1 with the angle from the
 * trace, and the quaternion with Eq 21b applied to the t's face normal. Where the printed
 * article differs from the mathematics (notes 3, 4, 6), a note says so beside the result.
 */
import type { Mat3 } from '../../core';
import { eulerFactors, quatConjugate, quatMultiply, quatRotate } from '../../core';
import type { Quat } from '../../core';
import type { LabState } from '../../state';
import type { Derived } from '../../state';
import { renderMath } from '../../render/katex';
import { texDegrees, texMatrix, texNumber, texTuple } from '../../render/tex';
import { h } from '../panel';
import { DEG } from '../../core/units';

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
  const chain = block('quat-chain', 'Two quarter turns, one after the other (§3.4, Eq 21b, W11)');
  const element = h('div', { class: 'readouts' }, matrix.el, euler.el, axis.el, quat.el, chain.el);
  // W11, worked by the core: the face normal (0, 0, 0, 1) turned by Rx90's quaternion, then by
  // Rz90's; each intermediate is shown, and the product q₂q₁ does both at once.
  {
    const r = Math.SQRT1_2;
    const q1: Quat = [r, r, 0, 0];
    const q2: Quat = [r, 0, 0, r];
    const v0: Quat = [0, 0, 0, 1];
    const turn = (q: Quat, v: Quat): Quat => quatMultiply(quatMultiply(q, v), quatConjugate(q));
    const v1 = turn(q1, v0);
    const v2 = turn(q2, v1);
    const both = quatMultiply(q2, q1);
    const t = (q: readonly number[]) => texTuple(q, 3);
    const half = '\\left(\\tfrac{1}{\\sqrt2},';
    renderMath(
      chain.math,
      [
        `\\begin{aligned} q_1 &= ${half}\\ \\tfrac{1}{\\sqrt2},\\ 0,\\ 0\\right)\\ (R_x 90^\\circ), & q_1\\,${t(v0)}\\,q_1^{*} &= ${t(v1)} \\\\ q_2 &= ${half}\\ 0,\\ 0,\\ \\tfrac{1}{\\sqrt2}\\right)\\ (R_z 90^\\circ), & q_2\\,${t(v1)}\\,q_2^{*} &= ${t(v2)} \\\\ q_2 q_1 &= ${t(both)}, & (q_2q_1)\\,${t(v0)}\\,(q_2q_1)^{*} &= ${t(turn(both, v0))} \\end{aligned}`,
        `\\begin{aligned} q_1 &= ${half}\\ \\tfrac{1}{\\sqrt2},\\ 0,\\ 0\\right) \\\\ q_1\\,${t(v0)}\\,q_1^{*} &= ${t(v1)} \\\\ q_2 &= ${half}\\ 0,\\ 0,\\ \\tfrac{1}{\\sqrt2}\\right) \\\\ q_2\\,${t(v1)}\\,q_2^{*} &= ${t(v2)} \\\\ q_2 q_1 &= ${t(both)} \\end{aligned}`,
      ],
      { display: true },
    );
    chain.say(
      `The face normal (0, 0, 1) goes to (0, −1, 0) after Rx90, then to (1, 0, 0) after Rz90. The product q₂q₁ = (½, ½, ½, ½) is one turn of 120° about (1, 1, 1)/√3 (W9), and does both at once.`,
    );
  }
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
