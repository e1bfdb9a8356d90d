/**
 * The MathML of patched formulas, brought up to date once the values are still. Chromium lays
 * MathML out (KaTeX's is clipped to a pixel, for screen readers), and while a value keeps
 * changing that layout cost as much as the rest of the frame's; it is written once the numbers
 * are still, or before printing. A screen reader reads the readout when the drag is over.
 */
import type { Slots } from './katexSlots';
import { writeSlotsMathml } from './katexSlots';
import type { Typeset } from './katexReadouts';
import { readouts } from './katexReadouts';

/** Notes that a formula's MathML shows older numbers than its HTML (written by `writeMathml`). */
export function mathmlLater(slots: Slots): void {
  readouts.staleMathml.add(slots);
}

/**
 * Puts every patched formula's latest numbers into its MathML (text nodes kept: only their
 * text). A sign in the MathML is a structure of its own (an <mo> beside the <mn>, in a row):
 * a formula whose signs changed is typeset again, once, by `retypeset`.
 */
export function writeMathml(retypeset: (element: HTMLElement, last: Typeset) => void): void {
  for (const slots of [...readouts.staleMathml]) {
    if (!slots.mathml[0]?.isConnected) continue;
    if (slots.resigned) {
      const last = readouts.typeset.get(slots.element);
      if (last?.slots === slots) retypeset(slots.element, last);
      continue;
    }
    writeSlotsMathml(slots);
  }
  readouts.staleMathml.clear();
}
