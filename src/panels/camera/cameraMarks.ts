/**
 * What the camera panel marks on its picture besides the lines: each direction's lines carried
 * on to their vanishing point, the vanishing points themselves (an arrow at the frame's edge for
 * one outside it), the principal point (movable while it is assumed), and the reference
 * circle's points with the ellipse through them.
 */
import type { Vec2 } from '../../core';
import { conicThroughPoints, ellipseOfConic } from '../../core';
import type { CameraDerived, CameraLine } from '../../state';
import { SCENE_AXES, rangeMessage } from '../../state';
import { textNumber } from '../../render/tex';
import { svgEl } from '../panel';
import { edgeArrow } from '../edgeArrow';
import { AXIS_COLOURS } from './axisColours';
import type { CameraFrame } from './frame';

/** Each line carried on, faintly, from its end nearer the vanishing point to that point. */
export function drawExtensions(
  layer: SVGGElement,
  f: CameraFrame,
  cam: CameraDerived,
  lines: readonly CameraLine[],
): void {
  // Far-off points are drawn towards, not to: enormous coordinates cost the renderer dearly.
  const far = 3 * Math.max(f.width, f.height);
  const clamp = (x: number): number => Math.max(-far, Math.min(far, x));
  layer.replaceChildren();
  for (const [i, line] of lines.entries()) {
    const vp = cam.vanishingPoints[line.dir];
    if (!vp) continue;
    // From the end nearer the vanishing point, on to it.
    const dFrom = Math.hypot(line.from[0] - vp[0], line.from[1] - vp[1]);
    const dTo = Math.hypot(line.to[0] - vp[0], line.to[1] - vp[1]);
    const near = dFrom < dTo ? line.from : line.to;
    layer.append(
      svgEl('line', {
        x1: f.X(near[0]),
        y1: f.Y(near[1]),
        x2: clamp(f.X(vp[0])),
        y2: clamp(f.Y(vp[1])),
        stroke: AXIS_COLOURS[line.dir],
        'data-extension': i,
      }),
    );
  }
}

/** The vanishing points, labelled; one off the frame is an arrow at the frame's edge. */
export function drawVanishingPoints(layer: SVGGElement, f: CameraFrame, cam: CameraDerived): void {
  layer.replaceChildren();
  for (const a of SCENE_AXES) {
    const vp = cam.vanishingPoints[a];
    if (!vp) continue;
    const x = f.X(vp[0]);
    const y = f.Y(vp[1]);
    const inside = x >= 0 && x <= f.width && y >= 0 && y <= f.height;
    const g = svgEl('g', { class: 'vp', 'data-camera-vp': a });
    const label = `${a}: (${textNumber(vp[0], 3)}, ${textNumber(vp[1], 3)})`;
    if (inside) {
      g.append(svgEl('circle', { cx: x, cy: y, r: 5, fill: AXIS_COLOURS[a] }));
      const t = svgEl('text', { x: x + 8, y: y - 8 });
      t.textContent = label;
      g.append(t);
    } else {
      // Off the frame: an arrow at the frame's edge, pointing at it.
      const cx = f.width / 2;
      const cy = f.height / 2;
      const arrow = edgeArrow(x, y, f.width, f.height, AXIS_COLOURS[a]);
      const [ex, ey] = arrow.at;
      g.append(arrow.element);
      // Inside the frame, on the arrow's side: anchored at its end on the right, its start on
      // the left, so that it never runs off whatever the label's size on screen.
      const right = ex > cx + f.width / 4;
      const left = ex < cx - f.width / 4;
      const t = svgEl('text', {
        x: right ? f.width - 8 : left ? 8 : ex,
        y: ey > cy ? ey - 18 : ey + 30,
        'text-anchor': right ? 'end' : left ? 'start' : 'middle',
      });
      t.textContent = `${label} →`;
      g.append(t);
    }
    layer.append(g);
  }
}

/** The principal point: a cross, focusable and movable while it is assumed (fewer than three directions). */
export function drawPrincipal(layer: SVGGElement, f: CameraFrame, cam: CameraDerived): void {
  layer.replaceChildren();
  const p = cam.principal;
  const px = f.X(p[0]);
  const py = f.Y(p[1]);
  const computed = SCENE_AXES.every((a) => cam.vanishingPoints[a]);
  const mark = svgEl('g', {
    class: computed ? 'cam-principal computed' : 'cam-principal',
    ...(computed
      ? {}
      : {
          'data-principal': '',
          tabindex: 0,
          role: 'button',
          'aria-roledescription': 'principal point',
          'aria-label': `principal point at u ${textNumber(p[0], 3)}, v ${textNumber(p[1], 3)}. Arrow keys move it.`,
        }),
  });
  mark.append(
    svgEl('circle', { cx: px, cy: py, r: 9, class: 'hit' }),
    svgEl('path', { d: `M${px - 8},${py}H${px + 8}M${px},${py - 8}V${py + 8}` }),
  );
  layer.append(mark);
}

/** The reference circle's points and, once there are five, the ellipse through them. */
export function drawCircle(layer: SVGGElement, f: CameraFrame, c: readonly number[]): void {
  layer.replaceChildren();
  for (let i = 0; i + 1 < c.length; i += 2)
    layer.append(
      svgEl('circle', { cx: f.X(c[i]!), cy: f.Y(c[i + 1]!), r: 4, class: 'circle-point' }),
    );
  if (c.length === 10) {
    try {
      const pts: Vec2[] = [0, 1, 2, 3, 4].map((k) => [c[2 * k]!, c[2 * k + 1]!]);
      const e = ellipseOfConic(conicThroughPoints(pts)).ellipse;
      if (e)
        layer.append(
          svgEl('ellipse', {
            cx: f.X(e.centre[0]),
            cy: f.Y(e.centre[1]),
            rx: e.semiAxes[0] * f.k,
            ry: e.semiAxes[1] * f.k,
            transform: `rotate(${((-e.angle * 180) / Math.PI).toFixed(3)} ${f.X(e.centre[0])} ${f.Y(e.centre[1])})`,
            class: 'circle-fit',
          }),
        );
    } catch (e) {
      // No ellipse through these five points: derived.camera.circle says why in words.
      rangeMessage(e);
    }
  }
}
