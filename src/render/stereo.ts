/**
 * Two eyes' pictures made into one (§1): side by side for parallel viewing (the left eye's on
 * the left) or for crossed viewing (swapped), or a red–cyan anaglyph — the left eye's picture in
 * the red channel, the right eye's in green and blue — for ordinary red–cyan glasses.
 */
export type StereoLayout = 'parallel' | 'cross' | 'anaglyph';

/** Red for the left eye and cyan for the right, as anaglyph glasses filter them. */
export const ANAGLYPH_LEFT = '#ff0000';
export const ANAGLYPH_RIGHT = '#00ffff';

/** Each eye's picture size in device pixels, for a target of `width` × `height`. */
export function eyeSize(
  layout: StereoLayout,
  width: number,
  height: number,
): { width: number; height: number } {
  return layout === 'anaglyph'
    ? { width, height }
    : { width: Math.max(1, Math.floor(width / 2)), height };
}

/**
 * Draws the two eyes' pictures (2-D canvases of `eyeSize`) into `target` (width × height device
 * pixels). The eyes' canvases are changed (anaglyph filters them in place).
 */
export function composeStereo(
  target: HTMLCanvasElement,
  left: HTMLCanvasElement,
  right: HTMLCanvasElement,
  layout: StereoLayout,
  width: number,
  height: number,
): void {
  if (target.width !== width || target.height !== height) {
    target.width = width;
    target.height = height;
  }
  const ctx = target.getContext('2d');
  if (!ctx) return;
  ctx.globalCompositeOperation = 'source-over';
  ctx.clearRect(0, 0, width, height);
  if (layout !== 'anaglyph') {
    const [first, second] = layout === 'parallel' ? [left, right] : [right, left];
    const half = Math.floor(width / 2);
    ctx.drawImage(first, 0, 0);
    ctx.drawImage(second, half, 0);
    return;
  }
  filter(left, ANAGLYPH_LEFT);
  filter(right, ANAGLYPH_RIGHT);
  ctx.drawImage(left, 0, 0);
  ctx.globalCompositeOperation = 'lighter';
  ctx.drawImage(right, 0, 0);
  ctx.globalCompositeOperation = 'source-over';
}

/** Keeps only the channels of `colour` (multiplies the picture by it). */
function filter(canvas: HTMLCanvasElement, colour: string): void {
  const ctx = canvas.getContext('2d');
  if (!ctx) return;
  ctx.globalCompositeOperation = 'multiply';
  ctx.fillStyle = colour;
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  ctx.globalCompositeOperation = 'source-over';
}
