/**
 * Shaping h(θ) by hand (W13): a drag on the h plot sets the perturbation's amplitude a, the value
 * of h where it is largest. By mouse at once; by finger under the touch contract
 * (render/fingers.ts): a sideways or held drag, or a tap, sets a; a steep swipe scrolls the page;
 * a pinch zooms it and puts a back.
 */
import type { LabState, StateInput } from '../../state';
import { perturbation } from '../../state';
import type { LinePlot } from '../../render/plot';
import { fingerGestures } from '../../render/fingers';
import { attempt } from '../controls';
import { DEG } from '../../core/units';

/** Lets a drag on `plot` (θ across, h up) set the amplitude of the state's perturbation. */
export function shapeByDrag(
  plot: LinePlot,
  st: () => LabState,
  set: (input: StateInput) => unknown,
  report: (m: string | null) => void,
): void {
  let dragging = false;
  /** h(θ) of amplitude 1, of the state's shape and n. */
  const shapeAt = (theta: number): number => {
    const s = st();
    return perturbation({ ...s, perturb: [1, s.perturb[1]] })!(theta);
  };
  const onDrag = (e: PointerEvent): void => {
    const [thetaPlot, y] = plot.dataAt(e);
    const tm = st().thetaMax * DEG;
    const theta = Math.max(1e-3, Math.min(tm - 1e-3, thetaPlot));
    const u = shapeAt(theta);
    if (Math.abs(u) < 0.2) return; // too near a zero of h to read an amplitude
    const a = Math.max(-0.05, Math.min(0.05, y / u));
    attempt(() => set({ perturb: [Number(a.toFixed(5)), st().perturb[1]] }), report);
  };
  let before: LabState['perturb'] = st().perturb;
  fingerGestures(plot.svg, {
    begin(down) {
      before = st().perturb;
      dragging = true;
      onDrag(down);
      return true;
    },
    move: (e) => dragging && onDrag(e),
    end: () => (dragging = false),
    cancel() {
      dragging = false;
      attempt(() => set({ perturb: before }), report);
    },
    tap: (e) => onDrag(e),
  });
  plot.svg.style.touchAction = 'pan-y pinch-zoom';
  plot.svg.style.cursor = 'ns-resize';
}
