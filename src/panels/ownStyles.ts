/**
 * A panel's own stylesheet, adopted into the shadow root it mounts in when its code arrives, so
 * that a page without that panel never downloads its rules (the projective panel's, say).
 * Returns the function that takes them away again.
 */
import { constructSheet } from '../render/katexStyles';
import { h } from './panel';

export function adoptOwnStyles(container: Element, css: string): () => void {
  const root = container.getRootNode();
  if (root instanceof ShadowRoot) {
    const sheet = constructSheet(css);
    if (sheet) {
      root.adoptedStyleSheets = [...root.adoptedStyleSheets, sheet];
      return () => {
        root.adoptedStyleSheets = root.adoptedStyleSheets.filter((s) => s !== sheet);
      };
    }
  }
  // No constructable stylesheets (or no shadow root): a <style> beside the panel.
  const style = h('style', {});
  style.textContent = css;
  container.prepend(style);
  return () => style.remove();
}
