/**
 * The camera panel's state keys and derived values (embed-api.md, `panel="camera"`): `lines`
 * and `principal` parse, print and round-trip through a URL; bad lines are refused with the
 * state kept; `derived.camera` gives back the viewer whose picture the lines were drawn on.
 */
import { describe, expect, it } from 'vitest';
import type { Vec2, Vec3 } from '../../src/core';
import { figure6Boxes, projectLinear, toViewer } from '../../src/core';
import type { SceneAxis } from '../../src/state';

/** A line typed by its two ends. */
type Drawn = { readonly dir: SceneAxis; readonly from: Vec2; readonly to: Vec2 };
import { LabStore, cameraOf, formatValue, queryFromState, readQuery } from '../../src/state';

const DEG = Math.PI / 180;

/** Lines along the green box's edges (the scene's axes) as a viewer at the origin sees them. */
function greenLines(yaw: number, pitch: number, d: number): Drawn[] {
  const green = figure6Boxes()[0]!;
  const dirOf = (a: Vec3, b: Vec3): 'x' | 'y' | 'z' =>
    a[0] !== b[0] ? 'x' : a[1] !== b[1] ? 'y' : 'z';
  return green.edges.map(([i, j]) => {
    const a = green.corners[i]!;
    const b = green.corners[j]!;
    const p = (q: Vec3) => projectLinear(toViewer(q, [0, 0, 0], yaw * DEG, pitch * DEG), d) as Vec2;
    return { dir: dirOf(a, b), from: p(a), to: p(b) };
  });
}

describe('the lines key', () => {
  it('reads and writes x:u1,v1,u2,v2;… and survives a URL', () => {
    const store = new LabStore({ lines: 'x:0,0,1,0.5; Z:-1,0.25,0,1e-3;y:0.5,-1,0.5,1' });
    expect(store.state.lines).toEqual([
      {
        dir: 'x',
        from: [0, 0],
        to: [1, 0.5],
        points: [
          [0, 0],
          [1, 0.5],
        ],
      },
      {
        dir: 'z',
        from: [-1, 0.25],
        to: [0, 0.001],
        points: [
          [-1, 0.25],
          [0, 0.001],
        ],
      },
      {
        dir: 'y',
        from: [0.5, -1],
        to: [0.5, 1],
        points: [
          [0.5, -1],
          [0.5, 1],
        ],
      },
    ]);
    expect(formatValue(store.state.lines)).toBe('x:0,0,1,0.5;z:-1,0.25,0,0.001;y:0.5,-1,0.5,1');
    const q = queryFromState(store.state, 'camera');
    expect(q).toContain('lines=x:0,0,1,0.5;z:-1,0.25,0,0.001;y:0.5,-1,0.5,1');
    const back = new LabStore();
    expect(back.applyLenient(readQuery(q).input)).toEqual([]);
    expect(back.state.lines).toEqual(store.state.lines);
    // The default (no lines) is not written.
    expect(queryFromState(new LabStore().state, 'camera')).not.toContain('lines');
  });

  it('refuses malformed lines, naming the key, and keeps the state', () => {
    const store = new LabStore({ lines: 'x:0,0,1,1;z:0,1,1,0' });
    const before = store.state;
    for (const bad of [
      'x:0,0,0,0',
      'w:0,0,1,1',
      'x:0,0,1',
      'x0,0,1,1',
      'x:0,0,1,NaN',
      'x:0,0,1,1e9',
      Array.from({ length: 61 }, () => 'x:0,0,1,1').join(';'),
      [{ dir: 'x', from: [0, 0] }],
      42,
    ]) {
      expect(() => store.setState({ lines: bad as never })).toThrow(/^lines: /);
      expect(store.state).toBe(before);
    }
    expect(() => store.setState({ lines: 'x:0,0,0,0' })).toThrow(/two equal ends/);
    // A page load with bad lines reports them and keeps the default.
    const fresh = new LabStore();
    const errors = fresh.applyLenient({ lines: 'x:1,1,1,1', yaw: '10' });
    expect(errors).toEqual([expect.stringMatching(/^lines: line 1 has two equal ends/)]);
    expect(fresh.state.lines).toEqual([]);
    expect(fresh.state.yaw).toBe(10);
  });

  it('takes typed lines, and a change of one end is a change', () => {
    const store = new LabStore();
    const lines: Drawn[] = [{ dir: 'x', from: [0, 0], to: [1, 0] }];
    expect(store.setState({ lines })).toBe(true);
    expect(store.setState({ lines: [{ dir: 'x', from: [0, 0], to: [1, 0] }] })).toBe(false);
    expect(store.setState({ lines: [{ dir: 'x', from: [0, 0], to: [1, 0.1] }] })).toBe(true);
    expect(Object.isFrozen(store.state.lines[0])).toBe(true);
  });

  it('reads the principal point: centre or u,v', () => {
    expect(new LabStore({ principal: ' centre ' }).state.principal).toBe('centre');
    expect(new LabStore({ principal: '0.1,-0.2' }).state.principal).toEqual([0.1, -0.2]);
    expect(() => new LabStore().setState({ principal: 'middle' })).toThrow(/^principal: /);
  });
});

describe('derived.camera', () => {
  it('gives back the viewer from lines along a box’s edges (three directions)', () => {
    const store = new LabStore({ lines: greenLines(25, -15, 1.3) });
    const c = store.derived.camera;
    expect(c.d).toBeCloseTo(1.3, 9);
    expect(c.yaw).toBeCloseTo(25, 8);
    expect(c.pitch).toBeCloseTo(-15, 8);
    expect(c.roll).toBeCloseTo(0, 8);
    expect(c.principal[0]).toBeCloseTo(0, 9);
    expect(c.status).toEqual({ x: 'finite', y: 'finite', z: 'finite' });
    expect(c.rms.x).toBeLessThan(1e-12);
    expect(c.problem).toBeNull();
    // fov of the frame: the group's own picture is d·tan(45°) either side at d = 1, fov 90.
    expect(c.fov).toBeCloseTo((2 * Math.atan(1 / 1.3)) / DEG, 9);
  });

  it('gives d by Eq 4 from two directions on a level view, with the principal point at the centre', () => {
    const lines = greenLines(30, 0, 1).filter((l) => l.dir !== 'y');
    const c = cameraOf(new LabStore({ lines }).state);
    expect(c.vanishingPoints.x![1]).toBeCloseTo(0, 12);
    // u_x · u_z = −d²
    expect(c.vanishingPoints.x![0] * c.vanishingPoints.z![0]).toBeCloseTo(-1, 12);
    expect(c.d).toBeCloseTo(1, 12);
    expect(c.yaw).toBeCloseTo(30, 10);
  });

  it('says what is missing, and flags a line far from the others', () => {
    expect(cameraOf(new LabStore().state).problem).toMatch(/No lines yet/);
    const one = cameraOf(new LabStore({ lines: 'x:0,0,1,0.1' }).state);
    expect(one.problem).toMatch(/Too few vanishing points.*x has one line/);
    const parallel = cameraOf(
      new LabStore({ lines: 'x:0,0,1,0;x:0,1,1,1;z:0,0,1,1;z:1,0,0,1' }).state,
    );
    expect(parallel.status.x).toBe('parallel');
    expect(parallel.infinity.x).toEqual([1, 0]);
    expect(parallel.problem).toMatch(/x’s lines are parallel/);
    // Three vanishing points of an obtuse triangle: no real d.
    const obtuse = cameraOf(
      new LabStore({
        lines:
          'x:0,0,0.5,0.1;x:0,0,0.5,-0.1;y:1,0,1.5,0.1;y:1,0,1.5,-0.1;z:0.5,0.1,0.4,0.3;z:0.5,0.1,0.6,0.3',
      }).state,
    );
    expect(obtuse.d).toBeNull();
    expect(obtuse.problem).toMatch(/acute|real d/);
    // A wrong line among good ones.
    const lines = greenLines(25, -15, 1.3);
    const bad = lines.findIndex((l) => l.dir === 'x');
    const wrong = lines.map((l, i) =>
      i === bad ? { ...l, to: [l.to[0], l.to[1] + 0.2] as const } : l,
    );
    const c = cameraOf(new LabStore({ lines: wrong }).state);
    expect(c.flagged[bad]).toBe(true);
    expect(c.flagged.filter(Boolean)).toHaveLength(1);
    expect(c.rms.x).toBeGreaterThan(0.01);
  });

  it('estimates d a second time from five points on the image of a circle lying flat', () => {
    const yaw = 20;
    const pitch = -25;
    const d = 1.1;
    const circle: number[] = [];
    for (let k = 0; k < 5; k++) {
      const t = 0.4 + (k * 2 * Math.PI) / 5;
      const p: Vec3 = [-0.4 + 0.6 * Math.cos(t), -2, 4.5 + 0.6 * Math.sin(t)];
      circle.push(...(projectLinear(toViewer(p, [0, 0, 0], yaw * DEG, pitch * DEG), d) as Vec2));
    }
    const c = cameraOf(new LabStore({ lines: greenLines(yaw, pitch, d), circle }).state);
    expect(c.circle.d).toBeCloseTo(d, 8);
    expect(c.circle.residual).toBeLessThan(1e-8);
    const partial = cameraOf(new LabStore({ circle: circle.slice(0, 6) }).state);
    expect(partial.circle.problem).toMatch(/2 more points/);
    const noHorizon = cameraOf(new LabStore({ circle }).state);
    expect(noHorizon.circle.problem).toMatch(/horizon/);
  });

  it('refuses a viewer no lens could be: a field of view past 175° (a vanishing point at the principal point)', () => {
    // x's lines meet at (e, 0), z's at (−1, 0): Eq 4 gives d² = e, so d → 0 and the view → 180°.
    const linesMeeting = (e: number): Drawn[] => [
      { dir: 'x', from: [e + 0.5, 0.5], to: [e + 1, 1] },
      { dir: 'x', from: [e + 0.5, -0.5], to: [e + 1, -1] },
      { dir: 'z', from: [-0.5, 0.25], to: [0, 0.5] },
      { dir: 'z', from: [-0.5, -0.25], to: [0, -0.5] },
    ];
    const sane = cameraOf(new LabStore({ lines: linesMeeting(0.25) }).state, 1);
    expect(sane.d).toBeCloseTo(0.5, 9);
    expect(sane.fov).toBeCloseTo((2 * Math.atan(2)) / DEG, 9);
    expect(sane.problem).toBeNull();
    // d = 0.05 (174.3°) is still a fisheye's view; d = 0.00316 (179.6°) is refused.
    const edge = cameraOf(new LabStore({ lines: linesMeeting(0.0025) }).state, 1);
    expect(edge.fov).toBeCloseTo((2 * Math.atan(20)) / DEG, 6);
    expect(edge.problem).toBeNull();
    const refused = cameraOf(new LabStore({ lines: linesMeeting(1e-5) }).state, 1);
    expect(refused.d).toBeNull();
    expect(refused.fov).toBeNull();
    expect(refused.yaw).toBeNull();
    expect(refused.problem).toMatch(/^No lens could take this picture: .* 179\.6°/);
  });
});
