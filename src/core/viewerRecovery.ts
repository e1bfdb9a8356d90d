/**
 * The viewer recovered from a picture (§2 turned round). Eq 1 sends a direction (x, y, z) of the
 * viewer's frame to its vanishing point d·(x, y)/z (Eq 3); so lines drawn along edges that are
 * parallel in the scene meet at that point, and the vanishing points of three perpendicular
 * directions give the viewer back: the principal point is the orthocentre of their triangle and
 * (v₁ − p)·(v₂ − p) = −d² for any two of them — Eq 4, u_g = −d²/u_b, when p = 0 and both lie on
 * the horizon.
 */
import { checkPoint } from './validate';
import type { Vec2, Vec3 } from './types';
import { directionToViewer } from './viewer';

/** Condition number of the lines' normal matrix beyond which they count as parallel. */
export const PARALLEL_CONDITION = 1e12;

/**
 * The point of the picture nearest to every line in least squares (the sum of squared
 * perpendicular distances), each line given by two distinct points. Parallel lines (the 2×2
 * system's condition number above 1e12) meet at infinity: `point` is null and `direction` their
 * common unit direction (pointing right, or up when vertical); otherwise `direction` is null.
 * `rms` is the root-mean-square distance of the lines from `point` (0 when it is null).
 * Fewer than two lines, or a line whose two points coincide, is a RangeError.
 */
export function vanishingPointOfLines(lines: readonly (readonly [Vec2, Vec2])[]): {
  point: Vec2 | null;
  direction: Vec2 | null;
  rms: number;
} {
  if (!Array.isArray(lines) || lines.length < 2)
    throw new RangeError('lines must hold at least two lines, each [[u1, v1], [u2, v2]]');
  const parsed = lines.map((line, i) => {
    if (!Array.isArray(line) || line.length !== 2)
      throw new RangeError(`lines[${i}] must be two points [[u1, v1], [u2, v2]]`);
    const a = checkPoint(line[0], `lines[${i}][0]`);
    const b = checkPoint(line[1], `lines[${i}][1]`);
    const du = b[0] - a[0];
    const dv = b[1] - a[1];
    const len = Math.hypot(du, dv);
    if (!(len > 0)) throw new RangeError(`lines[${i}] has two equal points: a line needs two`);
    return { a, t: [du / len, dv / len] as const };
  });
  // Work about the points' mean, for precision far from the origin.
  let cu = 0;
  let cv = 0;
  for (const { a } of parsed) {
    cu += a[0] / parsed.length;
    cv += a[1] / parsed.length;
  }
  // Each line: unit normal n and offset c, n·x = c.
  let a11 = 0;
  let a12 = 0;
  let a22 = 0;
  let b1 = 0;
  let b2 = 0;
  const rows = parsed.map(({ a, t }) => {
    const n = [-t[1], t[0]] as const;
    const c = n[0] * (a[0] - cu) + n[1] * (a[1] - cv);
    a11 += n[0] * n[0];
    a12 += n[0] * n[1];
    a22 += n[1] * n[1];
    b1 += n[0] * c;
    b2 += n[1] * c;
    return { n, c };
  });
  // Eigenvalues of the symmetric 2×2 normal matrix.
  const mean = (a11 + a22) / 2;
  const spread = Math.hypot((a11 - a22) / 2, a12);
  const big = mean + spread;
  const small = mean - spread;
  if (!(small > 0) || big / small > PARALLEL_CONDITION) {
    // The common direction: the eigenvector of the smallest eigenvalue (the lines' tangent).
    let du = a12;
    let dv = small - a11;
    if (Math.hypot(du, dv) < 1e-300) [du, dv] = a11 <= a22 ? [1, 0] : [0, 1];
    const len = Math.hypot(du, dv);
    let dir: [number, number] = [du / len, dv / len];
    if (dir[0] < 0 || (dir[0] === 0 && dir[1] < 0)) dir = [-dir[0], -dir[1]];
    return { point: null, direction: [dir[0] + 0, dir[1] + 0], rms: 0 };
  }
  const det = a11 * a22 - a12 * a12;
  const x = (a22 * b1 - a12 * b2) / det;
  const y = (a11 * b2 - a12 * b1) / det;
  let sum = 0;
  for (const { n, c } of rows) {
    const r = n[0] * x + n[1] * y - c;
    sum += r * r;
  }
  return { point: [x + cu, y + cv], direction: null, rms: Math.sqrt(sum / rows.length) };
}

export interface RecoveredViewer {
  /** Distance of the picture plane, in picture units. */
  readonly d: number;
  /** Radians: turned right by yaw, looking up by pitch, both in (−π/2, π/2). */
  readonly yaw: number;
  readonly pitch: number;
  /** Radians in (−π/2, π/2]: > 0 turns the viewer anticlockwise about the line of sight, so the horizon slopes down to the right. */
  readonly roll: number;
  /** The foot of the line of sight on the picture. */
  readonly principal: Vec2;
}

type Axis = 'x' | 'y' | 'z';
const AXES: readonly Axis[] = ['x', 'y', 'z'];

const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
const unit = (v: Vec3): Vec3 => {
  const n = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / n, v[1] / n, v[2] / n];
};

/**
 * A world direction (article frame) as the viewer sees it: `toViewer`'s yaw and pitch, then the
 * roll (the picture turns clockwise by `roll` when the viewer turns anticlockwise).
 */
export function directionToRolledViewer(d: Vec3, yaw: number, pitch: number, roll: number): Vec3 {
  const [x, y, z] = directionToViewer(d, yaw, pitch);
  const c = Math.cos(roll);
  const s = Math.sin(roll);
  return [x * c + y * s, -x * s + y * c, z];
}

/**
 * The viewer (at the origin of the scene) whose picture has these finite vanishing points for
 * the scene's x, y and z directions. With all three, the principal point is the orthocentre of
 * their triangle and d follows from (vᵢ − p)·(vⱼ − p) = −d² (the mean over the three pairs);
 * with two, the principal point is `options.principal` (default (0, 0)) and the third direction
 * is the cross product of the two. Angles in radians: yaw and pitch in (−π/2, π/2) such that
 * `toViewer` with them (then the roll) puts the vanishing points where they are, roll in
 * (−π/2, π/2]. Fewer than two finite vanishing points, two that coincide, or a triangle that
 * is not acute (no real d) is a RangeError.
 */
export function viewerFromVanishingPoints(
  vps: { x?: Vec2 | null; y?: Vec2 | null; z?: Vec2 | null },
  options: { principal?: Vec2 } = {},
): RecoveredViewer {
  const given = AXES.filter((a) => vps?.[a] !== undefined && vps[a] !== null).map((a) => ({
    axis: a,
    v: checkPoint(vps[a], `vps.${a}`),
  }));
  if (given.length < 2)
    throw new RangeError('vps must hold at least two finite vanishing points (of x, y, z)');
  for (let i = 0; i < given.length; i++)
    for (let j = i + 1; j < given.length; j++) {
      const a = given[i]!.v;
      const b = given[j]!.v;
      if (Math.hypot(a[0] - b[0], a[1] - b[1]) <= 1e-12 * (1 + Math.hypot(a[0], a[1])))
        throw new RangeError(
          `vps.${given[i]!.axis} and vps.${given[j]!.axis} coincide: perpendicular directions have distinct vanishing points`,
        );
    }
  let p: Vec2;
  if (given.length === 3) {
    const [a, b, c] = given.map((g) => g.v) as [Vec2, Vec2, Vec2];
    p = orthocentre(a, b, c);
  } else
    p =
      options.principal === undefined ? [0, 0] : checkPoint(options.principal, 'options.principal');
  const rel = given.map((g) => [g.v[0] - p[0], g.v[1] - p[1]] as const);
  const dots: number[] = [];
  for (let i = 0; i < rel.length; i++)
    for (let j = i + 1; j < rel.length; j++)
      dots.push(rel[i]![0] * rel[j]![0] + rel[i]![1] * rel[j]![1]);
  if (!dots.every((x) => x < 0))
    throw new RangeError(
      given.length === 3
        ? 'vps: the triangle of the three vanishing points is not acute, so no real d exists'
        : 'vps: seen from the principal point the two vanishing points are not on opposite sides ((v₁ − p)·(v₂ − p) must be < 0), so no real d exists',
    );
  const d = Math.sqrt(-dots.reduce((s, x) => s + x, 0) / dots.length);
  // The viewer-frame directions of the given axes, up to sign.
  const dirs = new Map<Axis, Vec3>(
    given.map((g, i) => [g.axis, unit([rel[i]![0], rel[i]![1], d])] as const),
  );
  let best: RecoveredViewer | null = null;
  for (const sx of [1, -1])
    for (const sy of [1, -1]) {
      const r = completeFrame(dirs, sx, sy);
      if (!r || !(r.z[2] > 0)) continue; // the scene's z must be in front (yaw, pitch in (−90°, 90°))
      const angles = anglesOf(r);
      if (!angles) continue;
      if (!best || Math.abs(angles.roll) < Math.abs(best.roll))
        best = { d, ...angles, principal: [p[0] + 0, p[1] + 0] };
    }
  if (!best)
    throw new RangeError('vps: no viewer turned by less than 90° gives these vanishing points');
  return best;
}

/** The orthocentre of a triangle (where its altitudes meet). */
function orthocentre(a: Vec2, b: Vec2, c: Vec2): Vec2 {
  // Solve (h − a)·(b − c) = 0 and (h − b)·(c − a) = 0.
  const m11 = b[0] - c[0];
  const m12 = b[1] - c[1];
  const m21 = c[0] - a[0];
  const m22 = c[1] - a[1];
  const r1 = a[0] * m11 + a[1] * m12;
  const r2 = b[0] * m21 + b[1] * m22;
  const det = m11 * m22 - m12 * m21;
  if (Math.abs(det) < 1e-300)
    throw new RangeError('vps: the three vanishing points lie on one line');
  return [(r1 * m22 - m12 * r2) / det, (m11 * r2 - m21 * r1) / det];
}

/** The three axes' directions, with signs sx, sy for x and y, completed by cross products (det +1). */
function completeFrame(
  dirs: Map<Axis, Vec3>,
  sx: number,
  sy: number,
): { x: Vec3; y: Vec3; z: Vec3 } | null {
  const scale = (v: Vec3 | undefined, s: number): Vec3 | undefined =>
    v && [v[0] * s, v[1] * s, v[2] * s];
  let x = scale(dirs.get('x'), sx);
  let y = scale(dirs.get('y'), sy);
  let z = dirs.get('z');
  if (x && y && z) {
    // Three measured directions: keep z, make y perpendicular, x = y × z (a rotation).
    const zy = y[0] * z[0] + y[1] * z[1] + y[2] * z[2];
    y = unit([y[0] - zy * z[0], y[1] - zy * z[1], y[2] - zy * z[2]]);
    const xx = cross(y, z);
    if (xx[0] * x[0] + xx[1] * x[1] + xx[2] * x[2] <= 0) return null; // signs not of a rotation
    x = xx;
  } else if (x && y) z = unit(cross(x, y));
  else if (y && z) x = unit(cross(y, z));
  else if (x && z) {
    if (sy === -1) return null; // y is computed, its sign is not a choice
    y = unit(cross(z, x));
  }
  if (!x || !y || !z) return null;
  return { x, y, z };
}

/**
 * Yaw, pitch and roll of the rotation whose columns are the world axes in the viewer's frame:
 * M = Roll · Pitch · Yaw (see `directionToRolledViewer`). Null when the roll is 90° or more.
 */
function anglesOf(r: {
  x: Vec3;
  y: Vec3;
  z: Vec3;
}): { yaw: number; pitch: number; roll: number } | null {
  // Row 3 (the z components) is (sin ψ cos θ, sin θ, cos ψ cos θ): roll leaves z alone.
  const pitch = Math.asin(Math.max(-1, Math.min(1, r.y[2])));
  const yaw = Math.atan2(r.x[2], r.z[2]);
  // The image of the world's x axis before the roll, and after it: the roll between them.
  const pre = directionToViewer([1, 0, 0], yaw, pitch);
  const roll = Math.atan2(pre[1] * r.x[0] - pre[0] * r.x[1], pre[0] * r.x[0] + pre[1] * r.x[1]);
  if (!(Math.abs(roll) <= Math.PI / 2 + 1e-12)) return null;
  return { yaw: yaw + 0, pitch: pitch + 0, roll: roll + 0 };
}
