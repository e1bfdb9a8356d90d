import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { LabStore, queryFromState, readQuery } from '../../src/state';
import { boardFrame, onBoard } from '../../src/state/projective';

/** Every number in a value, however deep. */
function numbersIn(x: unknown): number[] {
  if (typeof x === 'number') return [x];
  if (Array.isArray(x)) return x.flatMap(numbersIn);
  if (x && typeof x === 'object') return Object.values(x).flatMap(numbersIn);
  return [];
}

describe('derived.projective', () => {
  it('draws Fig 4’s Pascal figure on the board and in the default viewer’s picture', () => {
    const s = new LabStore();
    const p = s.derived.projective;
    expect(p.figure).toBe('pascal');
    expect(p.problem).toBeNull();
    expect(p.world.points).toHaveLength(6);
    // The board lies flat 1 below the eye, 2.5 ahead: its first point (150°) in the world.
    expect(s.state.hexagon[0]).toBe(150);
    const a = p.world.points3[0]!;
    expect(a[0]).toBeCloseTo(Math.cos((150 * Math.PI) / 180), 12);
    expect(a[1]).toBe(-1);
    expect(a[2]).toBeCloseTo(2.5 + Math.sin((150 * Math.PI) / 180), 12);
    // Eq 1 with d = 1.
    expect(p.picture.points[0]![0]).toBeCloseTo(a[0] / a[2], 12);
    expect(p.picture.points[0]![1]).toBeCloseTo(-1 / a[2], 12);
    expect(p.world.pascal!.residual).toBeLessThan(1e-12);
    expect(p.picture.pascal!.residual).toBeLessThan(1e-9);
    expect(p.picture.conicKind).toBe('ellipse');
    expect(p.world.crossRatio).not.toBeNull();
    expect(Math.abs(p.picture.crossRatio! - p.world.crossRatio!)).toBeLessThan(1e-9);
  });

  it('keeps incidence and the cross-ratio for any viewer, while lengths change', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -60, max: 60, noNaN: true }),
        fc.double({ min: -60, max: 10, noNaN: true }),
        fc.double({ min: -0.8, max: 1.5, noNaN: true }),
        fc.double({ min: -1.5, max: 1.5, noNaN: true }),
        fc.double({ min: 0.3, max: 3, noNaN: true }),
        (yaw, pitch, ey, ex, d) => {
          const s = new LabStore({ eye: [ex, ey, 0], yaw, pitch, d });
          for (const figure of ['pascal', 'brianchon', 'desargues'] as const) {
            s.setState({ figure });
            const p = s.derived.projective;
            if (p.problem) continue;
            if (figure === 'pascal') {
              expect(p.picture.pascal!.residual).toBeLessThan(1e-9);
              if (p.world.crossRatio !== null && p.picture.crossRatio !== null)
                expect(Math.abs(p.picture.crossRatio - p.world.crossRatio)).toBeLessThan(
                  1e-9 * Math.max(1, Math.abs(p.world.crossRatio)),
                );
            }
            if (figure === 'brianchon') expect(p.picture.brianchon!.residual).toBeLessThan(1e-9);
            if (figure === 'desargues') {
              expect(p.picture.desargues!.centreResidual).toBeLessThan(1e-9);
              expect(p.picture.desargues!.axisResidual).toBeLessThan(1e-9);
            }
            expect(numbersIn(p).every(Number.isFinite)).toBe(true);
          }
        },
      ),
      { numRuns: 150, seed: 11 },
    );
  });

  it('the circle’s picture goes ellipse → parabola → hyperbola as the eye’s plane crosses it (note 13)', () => {
    // The board flat at y = −1 from z = 1.5 to 3.5; the eye at the origin looking up by φ: the
    // eye's plane then meets the ground at z = tan φ, and the circle's near edge when tan φ = 1.5.
    const kindAt = (pitch: number): string =>
      new LabStore({ pitch }).derived.projective.picture.conicKind;
    const touching = (Math.atan(1.5) * 180) / Math.PI;
    expect(kindAt(0)).toBe('ellipse');
    expect(kindAt(-60)).toBe('ellipse');
    expect(kindAt(touching - 0.01)).toBe('ellipse');
    expect(kindAt(touching)).toBe('parabola');
    expect(kindAt(touching + 0.01)).toBe('hyperbola');
    const s = new LabStore({ pitch: 65 });
    expect(s.derived.projective.picture.conicKind).toBe('hyperbola');
    // Pascal holds on the hyperbola, its two branches included (points behind the eye).
    const p = s.derived.projective;
    expect(p.picture.points.some((x) => x === null)).toBe(true);
    expect(p.picture.algebraic.every((x) => x !== null)).toBe(true);
    expect(p.picture.pascal!.residual).toBeLessThan(1e-9);
  });

  it('a board seen edge-on says why, in words, and nothing is NaN', () => {
    // The eye in the board's plane: the board lies flat at the eye's height.
    const s = new LabStore({ board: [0, 0, 2.5, 0, 0] });
    const p = s.derived.projective;
    expect(p.problem).toMatch(/edge-on/);
    expect(p.picture.conicKind).toBe('degenerate');
    expect(p.picture.pascal).toBeUndefined();
    expect(numbersIn(p).every(Number.isFinite)).toBe(true);
  });

  it('the Riemann sphere: the grid’s far points approach N, and each family meets at its own pair of opposite directions', () => {
    const p = new LabStore({ figure: 'riemann' }).derived.projective;
    const r = p.riemann!;
    expect(r.samples.length).toBeGreaterThan(500);
    for (const line of r.lines.filter((l) => l.family !== 'circle')) {
      const far = r.samples[line.to - 1]!.sphere;
      expect(far[2]).toBeGreaterThan(0.99);
    }
    // The circle u² + v² = 1 is the equator.
    const circle = r.lines.find((l) => l.family === 'circle')!;
    for (let i = circle.from; i < circle.to; i++)
      expect(Math.abs(r.samples[i]!.sphere[2])).toBeLessThan(1e-15);
    // On the sphere of directions the far ends of the lines u = k tend to ±v.
    for (const line of r.directions.filter((l) => l.family === 'u')) {
      const end = line.dirs[line.dirs.length - 1]!;
      const dot = end[0] * r.vanishing.u[0] + end[1] * r.vanishing.u[1] + end[2] * r.vanishing.u[2];
      expect(Math.abs(dot)).toBeGreaterThan(0.999);
    }
  });

  it('the board frame: tilt 90 stands facing the default viewer, v up', () => {
    const f = boardFrame([0, 0, 3, 0, 90]);
    expect(f.v[1]).toBeCloseTo(1, 15);
    expect(f.normal[2]).toBeCloseTo(-1, 15);
    const g = boardFrame([0, 0, 3, 90, 0]);
    expect(g.v[0]).toBeCloseTo(1, 15); // yaw 90: away from the viewer is now +x
    expect(onBoard(g, [0, 1])).toEqual([1, 0, 3 + 6.123233995736766e-17]);
  });
});

describe('the projective keys', () => {
  it('refuses equal hexagon angles, naming hexagon, and keeps the state', () => {
    const s = new LabStore();
    const before = s.state.hexagon;
    expect(() => s.setState({ hexagon: [0, 60, 120, 180, 240, 360] })).toThrow(
      /^hexagon: .*points 1 and 6 are one point/,
    );
    expect(() => s.setState({ hexagon: '0,10,20' })).toThrow(/^hexagon/);
    expect(s.state.hexagon).toEqual(before);
  });

  it('refuses degenerate triangles and bad boards, naming the key', () => {
    const s = new LabStore();
    expect(() => s.setState({ triangles: [0, 0, 1, 1, 2, 2, 0, 1, 1, 0, 3, 3] })).toThrow(
      /^triangles: .*one line/,
    );
    expect(() => s.setState({ board: [0, 0, 0, 0, 200] })).toThrow(/^board/);
    expect(() => s.setState({ figure: 'circle' as never })).toThrow(/^figure/);
    expect(s.state.figure).toBe('pascal');
  });

  it('round-trips through a URL', () => {
    const s = new LabStore({
      figure: 'desargues',
      hexagon: [10, 80, 150, 200, 260, 330],
      board: '0.5,-1.2,3,20,35',
      triangles: '-0.4,-0.3,0.5,-0.2,0,0.5,-0.8,-0.6,1,-0.4,0,1',
    });
    const q = queryFromState(s.state, 'projective');
    expect(q).toContain('figure=desargues');
    const back = new LabStore(readQuery(q).input);
    expect(back.state.hexagon).toEqual([10, 80, 150, 200, 260, 330]);
    expect(back.state.board).toEqual([0.5, -1.2, 3, 20, 35]);
    expect(back.state.triangles).toEqual(s.state.triangles);
  });
});
