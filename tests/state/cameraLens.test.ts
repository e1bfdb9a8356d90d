/**
 * Lines of many points, the lens and how sure the camera is (embed-api.md `lines`, `lens`,
 * `derived.camera.lens` and `uncertainty`; issue 28): a box photographed through a barrel lens
 * gives its camera back once k₁ is fitted; the ± of d matches the scatter of d over many
 * noisy tracings; fragile answers are said in words.
 */
import { describe, expect, it } from 'vitest';
import type { SyntheticPhoto } from './photographed';
import { photographed, syntheticPhoto } from './photographed';
import {
  LabStore,
  OFF_CENTRE,
  cameraOf,
  formatValue,
  queryFromState,
  readQuery,
} from '../../src/state';

describe('lines of many points', () => {
  it('reads and writes x:u1,v1,u2,v2,u3,v3 and survives a URL', () => {
    const store = new LabStore({ lines: 'x:0,0,0.5,0.01,1,0;z:-1,0.25,0,0.001' });
    expect(store.state.lines[0]!.points).toEqual([
      [0, 0],
      [0.5, 0.01],
      [1, 0],
    ]);
    expect(store.state.lines[0]!.from).toEqual([0, 0]);
    expect(store.state.lines[0]!.to).toEqual([1, 0]);
    expect(formatValue(store.state.lines)).toBe('x:0,0,0.5,0.01,1,0;z:-1,0.25,0,0.001');
    const back = new LabStore();
    expect(back.applyLenient(readQuery(queryFromState(store.state, 'camera')).input)).toEqual([]);
    expect(back.state.lines).toEqual(store.state.lines);
  });

  it('refuses an odd count, too many points, or all points at one place, and keeps the state', () => {
    const store = new LabStore({ lines: 'x:0,0,1,1,2,2' });
    const before = store.state;
    for (const bad of [
      'x:0,0,1,1,2',
      `x:${Array.from({ length: 25 }, (_, i) => `${i},0`).join(',')}`,
      'x:1,1,1,1,1,1',
      [{ dir: 'x', points: [[0, 0]] }],
      [{ dir: 'x', points: [[0, 0], [1]] }],
    ]) {
      expect(() => store.setState({ lines: bad as never })).toThrow(/^lines: /);
      expect(store.state).toBe(before);
    }
    expect(() => store.setState({ lines: 'x:1,1,1,1,1,1' })).toThrow(/all its points at one place/);
  });

  it('takes typed points, and from / to beside them move the first and last', () => {
    const store = new LabStore({
      lines: [
        {
          dir: 'y',
          points: [
            [0, 0],
            [0, 0.5],
            [0, 1],
          ],
        },
      ],
    });
    const line = store.state.lines[0]!;
    store.setState({ lines: [{ ...line, from: [0.1, 0] }] });
    expect(store.state.lines[0]!.points).toEqual([
      [0.1, 0],
      [0, 0.5],
      [0, 1],
    ]);
  });
});

describe('the lens', () => {
  const truth = { yaw: 25, pitch: -15, d: 1.3 };

  it('fits k₁ from the bent edges and gives the camera back (the plumb-line method)', () => {
    const lines = photographed({ ...truth, k1: -0.05, n: 6 });
    const pinhole = cameraOf(new LabStore({ lines }).state);
    // Uncorrected, the bent edges give a wrong camera.
    expect(Math.abs(pinhole.d! - truth.d)).toBeGreaterThan(0.02);
    expect(pinhole.lens.rms).toBeGreaterThan(3e-4);
    const fitted = cameraOf(new LabStore({ lines, lens: 'fit' }).state);
    expect(fitted.lens.fitted).toBe(true);
    expect(fitted.lens.k1).toBeCloseTo(-0.05, 7);
    expect(fitted.lens.rms).toBeLessThan(1e-9);
    expect(fitted.d).toBeCloseTo(truth.d, 6);
    expect(fitted.yaw).toBeCloseTo(truth.yaw, 5);
    expect(fitted.pitch).toBeCloseTo(truth.pitch, 5);
    expect(fitted.roll).toBeCloseTo(0, 5);
    // Given exactly, the same.
    const given = cameraOf(new LabStore({ lines, lens: '-0.05' }).state);
    expect(given.lens).toMatchObject({ k1: -0.05, fitted: false, sigma: null });
    expect(given.d).toBeCloseTo(truth.d, 9);
    // The corrected lines are straight: each point on its fitted line.
    for (const s of given.straight) for (const r of s.residuals) expect(r).toBeLessThan(1e-9);
  });

  it('says what it needs: lines of three points for a fit; points inside a barrel lens’s fold', () => {
    const twoPoint = cameraOf(
      new LabStore({ lines: photographed({ ...truth, k1: 0, n: 2 }), lens: 'fit' }).state,
    );
    expect(twoPoint.lens.k1).toBe(0);
    expect(twoPoint.lens.problem).toMatch(/three or more points/);
    // The camera still comes from the lines, as with no lens.
    expect(twoPoint.d).toBeCloseTo(truth.d, 9);
    const folded = cameraOf(
      new LabStore({ lines: photographed({ ...truth, k1: 0, n: 3 }), lens: '-5' }).state,
    );
    expect(folded.d).toBeNull();
    expect(folded.problem).toMatch(/beyond the edge of what a barrel lens/);
    expect(() => new LabStore({ lens: 'fisheye' })).toThrow(
      /^lens: expected none, fit or a number/,
    );
    expect(() => new LabStore({ lens: '6' })).toThrow(/^lens: /);
  });
});

describe('how sure the camera is', () => {
  const truth = { yaw: 25, pitch: -15, d: 1.3 };

  it('has no ± where the lines fix the camera exactly, with nothing left over', () => {
    const c = cameraOf(
      new LabStore({
        lines: photographed({ ...truth, k1: 0, n: 2 }).filter(
          (l, i, all) => all.slice(0, i).filter((m) => m.dir === l.dir).length < 2,
        ),
      }).state,
    );
    expect(c.d).toBeCloseTo(truth.d, 9);
    expect(c.uncertainty).toEqual({ d: null, yaw: null, pitch: null, roll: null, fov: null });
  });

  it('gives a ± of d, yaw and pitch that matches their scatter over many noisy tracings', () => {
    // A third of a pixel on a picture 1,300 px wide: first-order propagation holds while the
    // scatter is small beside the lines (it overstates the spread of far larger scatter).
    const noise = 0.0005;
    const trials = 400;
    const ds: number[] = [];
    const yaws: number[] = [];
    const predicted: number[] = [];
    const predictedYaw: number[] = [];
    for (let t = 0; t < trials; t++) {
      const c = cameraOf(
        new LabStore({ lines: photographed({ ...truth, k1: 0, n: 5, noise, seed: 1 + 7919 * t }) })
          .state,
      );
      ds.push(c.d!);
      yaws.push(c.yaw!);
      predicted.push(c.uncertainty.d!);
      predictedYaw.push(c.uncertainty.yaw!);
    }
    const sd = (xs: number[]): number => {
      const m = xs.reduce((a, b) => a + b, 0) / xs.length;
      return Math.sqrt(xs.reduce((a, b) => a + (b - m) ** 2, 0) / (xs.length - 1));
    };
    const mean = (xs: number[]): number => xs.reduce((a, b) => a + b, 0) / xs.length;
    // Within 15 %: 400 trials know a standard deviation to about 3.5 %.
    expect(mean(predicted) / sd(ds)).toBeGreaterThan(0.85);
    expect(mean(predicted) / sd(ds)).toBeLessThan(1.15);
    expect(mean(predictedYaw) / sd(yaws)).toBeGreaterThan(0.85);
    expect(mean(predictedYaw) / sd(yaws)).toBeLessThan(1.15);
  });

  it('widens with a fitted k₁, which the points must also pay for', () => {
    const lines = photographed({ ...truth, k1: -0.05, n: 6, noise: 0.0005, seed: 3 });
    const given = cameraOf(new LabStore({ lines, lens: '-0.05' }).state);
    const fitted = cameraOf(new LabStore({ lines, lens: 'fit' }).state);
    expect(fitted.lens.k1).toBeCloseTo(-0.05, 1);
    expect(fitted.lens.sigma).toBeGreaterThan(0);
    expect(fitted.uncertainty.d!).toBeGreaterThan(given.uncertainty.d!);
  });

  it('warns of a far vanishing point, and says what an off-centre principal point does to d', () => {
    // Looking almost along the box's x edges' normal: x's vanishing point is far off.
    const c = cameraOf(
      new LabStore({ lines: photographed({ yaw: 3, pitch: -15, d: 1.3, k1: 0, n: 2 }) }).state,
    );
    expect(c.d).toBeCloseTo(1.3, 6);
    expect(c.warnings.some((w) => /The x vanishing point is \d+ half-widths/.test(w))).toBe(true);
    const calm = cameraOf(new LabStore({ lines: photographed({ ...truth, k1: 0, n: 2 }) }).state);
    expect(calm.warnings).toEqual([]);
    // Two directions' lines: the principal point is assumed, and moving it by 3.5 % of the
    // width moves d by offCentre at most, in one of eight directions.
    const two = photographed({ ...truth, k1: 0, n: 2 }).filter((l) => l.dir !== 'y');
    const base = cameraOf(new LabStore({ lines: two }).state);
    const hw = base.halfWidth;
    const r = OFF_CENTRE * 2 * hw;
    const worst = Math.max(
      ...Array.from({ length: 8 }, (_, k) => {
        const p = `${r * Math.cos((k * Math.PI) / 4)},${r * Math.sin((k * Math.PI) / 4)}`;
        return Math.abs(cameraOf(new LabStore({ lines: two, principal: p }).state).d! - base.d!);
      }),
    );
    expect(base.offCentre).toBeCloseTo(worst, 9);
    expect(base.offCentre).toBeGreaterThan(0.01);
    // With three directions the principal point is measured: no such sentence.
    expect(calm.offCentre).toBeNull();
  });
});

describe('synthetic photographs: 50 cameras, lenses up to |k₁| = 0.15, one pixel of noise', () => {
  // Viewers, lenses and noise drawn from a seeded generator: the same 50 cases every run.
  let seed = 20261221;
  const uniform = (lo: number, hi: number): number => {
    seed = (seed * 16807) % 2147483647;
    return lo + ((hi - lo) * seed) / 2147483647;
  };
  const cases = Array.from({ length: 50 }, (_, i) => {
    const k1 = (i % 2 ? 1 : -1) * uniform(0.03, 0.15);
    return syntheticPhoto({
      yaw: uniform(15, 40),
      pitch: -uniform(5, 25),
      d: uniform(0.9, 1.8),
      k1,
      n: 6,
      noise: 0.001,
      seed: 1 + i,
    });
  });
  const median = (xs: number[]): number => {
    const s = [...xs].sort((a, b) => a - b);
    return (s[(s.length - 1) >> 1]! + s[s.length >> 1]!) / 2;
  };
  const solve = (p: SyntheticPhoto, lens: string) =>
    cameraOf(new LabStore({ lines: p.lines, lens }).state, 1);

  it('recovers d within 2 % and k₁ within 20 % (medians), and its ± covers the true d', () => {
    const dErrors: number[] = [];
    const kErrors: number[] = [];
    let covered = 0;
    for (const p of cases) {
      const c = solve(p, 'fit');
      expect(c.problem).toBeNull();
      dErrors.push(Math.abs(c.d! - p.d) / p.d);
      kErrors.push(Math.abs(c.lens.k1 - p.k1) / Math.abs(p.k1));
      if (Math.abs(c.d! - p.d) <= 2 * c.uncertainty.d!) covered++;
    }
    expect(median(dErrors)).toBeLessThan(0.02);
    expect(median(kErrors)).toBeLessThan(0.2);
    expect(covered).toBeGreaterThanOrEqual(40);
  });

  it('solves once fitted every photo the lens made unsolvable, and is worse without the fit', () => {
    let unsolvable = 0;
    const dNone: number[] = [];
    for (const p of cases) {
      const none = solve(p, 'none');
      if (none.d === null) unsolvable++;
      else dNone.push(Math.abs(none.d - p.d) / p.d);
      expect(solve(p, 'fit').d).not.toBeNull();
    }
    // Nearly side-on views through a pincushion lens: its bend turns the near-parallel x
    // lines' convergence round, and no pinhole camera fits; the fitted lens gives one back.
    for (const [yaw, pitch] of [
      [5, -5],
      [5, -10],
      [8, -5],
    ] as const) {
      const p = syntheticPhoto({ yaw, pitch, d: 1.2, k1: 0.15, n: 6, noise: 0.001, seed: 3 });
      const none = solve(p, 'none');
      expect(none.d).toBeNull();
      expect(none.problem).toMatch(/not acute/);
      const fit = solve(p, 'fit');
      expect(Math.abs(fit.d! - p.d)).toBeLessThan(3 * fit.uncertainty.d!);
    }
    // The pinhole reading is the worse one.
    expect(median(dNone)).toBeGreaterThan(0.02);
    expect(unsolvable).toBeLessThan(cases.length);
  });
});
