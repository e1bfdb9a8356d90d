/**
 * A point off a picture, shown where the picture can: an arrow at the picture's edge, on the
 * line from the centre to the point, pointing at it.
 */
import { svgEl } from './panel';

/** The arrow for (x, y) (SVG units) outside a `width` × `height` picture, and where it sits. */
export function edgeArrow(
  x: number,
  y: number,
  width: number,
  height: number,
  colour: string,
): { readonly element: SVGPathElement; readonly at: readonly [number, number] } {
  const cx = width / 2;
  const cy = height / 2;
  const k = Math.min(
    (width / 2 - 16) / Math.max(1e-9, Math.abs(x - cx)),
    (height / 2 - 16) / Math.max(1e-9, Math.abs(y - cy)),
  );
  const ex = cx + (x - cx) * k;
  const ey = cy + (y - cy) * k;
  const angle = (Math.atan2(y - cy, x - cx) * 180) / Math.PI;
  const element = svgEl('path', {
    d: 'M 0 0 L -14 -7 L -14 7 Z',
    fill: colour,
    transform: `translate(${ex.toFixed(1)} ${ey.toFixed(1)}) rotate(${angle.toFixed(1)})`,
  });
  return { element, at: [ex, ey] };
}
