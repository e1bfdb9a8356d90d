/**
 * The row of buttons that offers a panel's worksheets (./worksheet.ts makes the files; a panel
 * may load it only when a button is pressed).
 */
import { h } from './panel';

/** A row of download buttons; each runs its action and reports a failure instead of throwing. */
export function downloadButtons(
  label: string,
  actions: readonly (readonly [string, string, () => void | Promise<void>])[],
  report: (m: string | null) => void,
): HTMLElement {
  const row = h('div', { class: 'buttons downloads', role: 'group', 'aria-label': label });
  for (const [text, name, run] of actions) {
    const b = h('button', { type: 'button', 'data-download': name }, text);
    b.addEventListener('click', () => {
      Promise.resolve()
        .then(run)
        .then(() => report(null))
        .catch((e: unknown) => report(e instanceof Error ? e.message : String(e)));
    });
    row.append(b);
  }
  return row;
}
