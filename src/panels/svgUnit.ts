/**
 * A drawing's scale on screen, for its text: `--unit` on an SVG is its user units per CSS pixel
 * (its viewBox's width over the width it is shown at), kept up to date as it is resized. Styles
 * then size labels in screen pixels — `max(13px, calc(12px * var(--unit)))` keeps a label at
 * least 12 px on screen however narrow the column, and the drawing's own size where it is wide.
 */
export function followUnit(svg: SVGSVGElement, changed?: () => void): () => void {
  if (typeof ResizeObserver === 'undefined') return () => {};
  let last = '';
  const watch = new ResizeObserver((entries) => {
    const shown = entries[entries.length - 1]!.contentRect.width;
    const units = svg.viewBox.baseVal?.width ?? 0;
    if (!(shown > 0) || !(units > 0)) return;
    const unit = (units / shown).toFixed(3);
    if (unit === last) return;
    last = unit;
    svg.style.setProperty('--unit', unit);
    changed?.();
  });
  watch.observe(svg);
  return () => watch.disconnect();
}
