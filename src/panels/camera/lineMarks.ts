/**
 * The drawn lines on the camera panel's picture: each line's fitted edge (through its points,
 * bent as the lens bends a straight edge when k₁ is not 0), a handle on every point, and, on
 * request, the lines as the lens corrects them (§1's barrel and pincushion distortion undone:
 * straight, dashed).
 */
import type { Vec2 } from '../../core';
import { distortPoint } from '../../core';
import type { CameraDerived, CameraLine } from '../../state';
import { textNumber } from '../../render/tex';
import { svgEl } from '../panel';
import { AXIS_COLOURS } from './axisColours';
import type { CameraFrame } from './frame';

/** A point's handle name: `from`, `to`, or the index of a point between them. */
export type PointKey = 'from' | 'to' | number;

/** The index in `line.points` of a handle's point. */
export function pointIndex(line: CameraLine, key: PointKey): number {
  return key === 'from' ? 0 : key === 'to' ? line.points.length - 1 : key;
}

/** The handle name of the k-th point of a line. */
export function pointKey(line: CameraLine, k: number): PointKey {
  return k === 0 ? 'from' : k === line.points.length - 1 ? 'to' : k;
}

/** Parses `data-handle="i:key"`. */
export function parseHandle(value: string): { line: number; key: PointKey } {
  const [i, key] = value.split(':') as [string, string];
  return { line: Number(i), key: key === 'from' || key === 'to' ? key : Number(key) };
}

/**
 * The SVG path of a line's fitted edge as the photo shows it: the straight line through the
 * corrected points, carried back through the lens (a curve when k₁ ≠ 0).
 */
export function edgePath(f: CameraFrame, cam: CameraDerived, i: number): string {
  const s = cam.straight[i];
  if (!s) return '';
  const { k1, centre } = cam.lens;
  const steps = k1 === 0 ? 1 : 32;
  const parts: string[] = [];
  for (let j = 0; j <= steps; j++) {
    const t = j / steps;
    const q: Vec2 = [s.from[0] + t * (s.to[0] - s.from[0]), s.from[1] + t * (s.to[1] - s.from[1])];
    const p = k1 === 0 ? q : distortPoint(q, k1, centre);
    parts.push(`${j ? 'L' : 'M'}${f.X(p[0]).toFixed(2)},${f.Y(p[1]).toFixed(2)}`);
  }
  return parts.join('');
}

export function drawLines(
  linesLayer: SVGGElement,
  handlesLayer: SVGGElement,
  f: CameraFrame,
  cam: CameraDerived,
  lines: readonly CameraLine[],
  tracing: number | null,
): void {
  linesLayer.replaceChildren();
  handlesLayer.replaceChildren();
  lines.forEach((line, i) => {
    const colour = AXIS_COLOURS[line.dir];
    const flagged = cam.flagged[i] ?? false;
    const g = svgEl('g', {
      'data-line': i,
      'data-dir': line.dir,
      'data-points': line.points.length,
      class: `cam-line${flagged ? ' flagged' : ''}${tracing === i ? ' tracing' : ''}`,
    });
    const d = edgePath(f, cam, i);
    g.append(
      svgEl('path', { d, class: 'hit' }),
      svgEl('path', { d, class: 'halo' }),
      svgEl('path', { d, class: 'stroke', stroke: colour }),
    );
    const title = svgEl('title');
    title.textContent = `${line.dir} line ${i + 1}, ${line.points.length} points${flagged ? ': far from the other ' + line.dir + ' lines' : ''} (click to change its direction)`;
    g.append(title);
    linesLayer.append(g);
    const n = line.points.length;
    line.points.forEach((p, k) => {
      const key = pointKey(line, k);
      const which =
        n === 2
          ? `${k === 0 ? 'first' : 'second'} end`
          : `point ${k + 1} of ${n}${k === 0 || k === n - 1 ? ' (an end)' : ''}`;
      const residual = n >= 3 ? cam.straight[i]?.residuals[k] : undefined;
      handlesLayer.append(
        svgEl('circle', {
          cx: f.X(p[0]),
          cy: f.Y(p[1]),
          r: key === 'from' || key === 'to' ? 9 : 7,
          class: typeof key === 'number' ? 'cam-handle cam-point' : 'cam-handle',
          stroke: colour,
          tabindex: 0,
          role: 'button',
          'aria-roledescription': n === 2 ? 'line end' : 'point on a line',
          'data-handle': `${i}:${key}`,
          'aria-label': `${line.dir} line ${i + 1}, ${which}, at u ${textNumber(p[0], 3)}, v ${textNumber(p[1], 3)}${residual !== undefined ? `, ${textNumber(residual, 2)} from its fitted edge` : ''}${flagged ? ', far from the others' : ''}. Arrow keys move it; + adds a point beside it; x, y or z sets the direction; Delete removes ${n > 2 ? 'the point' : 'the line'}.`,
        }),
      );
    });
  });
}

/** The lines as the lens corrects them: straight and dashed, with their corrected points. */
export function drawCorrected(
  layer: SVGGElement,
  f: CameraFrame,
  cam: CameraDerived,
  lines: readonly CameraLine[],
): void {
  layer.replaceChildren();
  if (cam.lens.k1 === 0) return;
  cam.straight.forEach((s, i) => {
    const line = lines[i];
    if (!line) return;
    const g = svgEl('g', {
      'data-corrected': i,
      stroke: AXIS_COLOURS[line.dir],
      fill: AXIS_COLOURS[line.dir],
    });
    g.append(
      svgEl('line', {
        x1: f.X(s.from[0]),
        y1: f.Y(s.from[1]),
        x2: f.X(s.to[0]),
        y2: f.Y(s.to[1]),
        class: 'corrected-line',
      }),
      ...s.points.map((p) =>
        svgEl('circle', { cx: f.X(p[0]), cy: f.Y(p[1]), r: 3, class: 'corrected-point' }),
      ),
    );
    layer.append(g);
  });
}
