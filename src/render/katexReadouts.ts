/**
 * Every typeset readout's bookkeeping, in one registry: what it shows (its forms, the form
 * chosen, its width, where its numbers are) and which queue, if any, it waits in. The modules
 * that typeset (katex.ts), schedule (katexSchedule.ts), choose forms by measuring
 * (katexMeasure.ts) and bring the MathML up to date (katexMathml.ts) all read and write this
 * one object; none keeps a list of its own.
 *
 * One readout's life: in `arrivals` until its first typesetting (done in slices) → shown, with
 * a `typeset` record, and in `unmeasured` until its width is read after a frame, then in
 * `widthsRead` until what that width calls for (its next form, say) is done → on each change
 * typeset at once, or in `pending` until its beat, or in `hidden` while it is away from the
 * screen; in `narrowed` while a drag keeps it in a narrower form than fits once still; its
 * slots in `staleMathml` until the values are still.
 */
import type { Slots } from './katexSlots';

/** What a readout shows. */
export interface Typeset {
  /** The forms, joined: what is shown when nothing changed. */
  key: string;
  forms: readonly string[];
  display: boolean;
  /** The form shown, and the box's width when it was chosen. */
  form: number;
  width: number;
  /** When it was last typeset (performance.now()). */
  at: number;
  /** Where its numbers are, when every number could be found (else null: typeset in full). */
  slots: Slots | null;
}

/** A value waiting to be typeset: its forms, widest first, and whether it is display math. */
export interface Job {
  readonly forms: readonly string[];
  readonly display: boolean;
}

/**
 * How a readout is typeset (katex.ts's `typesetNow`): `forms[from]`, or the first from it on
 * that fits; `live`, its value keeps changing (numbers alone are patched in place); `later`,
 * its form is chosen after the frame.
 */
export type TypesetNow = (
  element: HTMLElement,
  forms: readonly string[],
  display: boolean,
  from: number,
  live?: boolean,
  later?: boolean,
) => void;

/** A formula's width as read after a frame (katexMeasure.ts), with what it was read of. */
export interface WidthRead {
  /** Its value keeps changing. */
  readonly live: boolean;
  readonly width: number;
  readonly scroll: number;
  /** The typesetting whose width this is: a newer one arranges its own choosing. */
  readonly typeset: Typeset | undefined;
}

export const readouts = {
  /** What each readout shows now. */
  typeset: new WeakMap<Element, Typeset>(),
  /**
   * Never typeset yet, with the latest value; `chooseNow`: it is on show (typeset before), so
   * its form is chosen at once rather than after a frame.
   */
  arrivals: new Map<HTMLElement, Job & { readonly chooseNow: boolean }>(),
  /** Changed again within its beat: typeset at the next one (katexSchedule.ts). */
  pending: new Map<HTMLElement, Job>(),
  /** Changed while away from the screen: typeset when it nears it, or once still. */
  hidden: new Map<HTMLElement, Job>(),
  /** Whether a typeset readout is near the screen (unknown: near). */
  near: new WeakMap<Element, boolean>(),
  /** Shown in a narrower form while values changed: the widest is tried again once still. */
  narrowed: new Set<HTMLElement>(),
  /** To measure after the next frame, each with whether its value keeps changing. */
  unmeasured: new Map<HTMLElement, boolean>(),
  /**
   * Measured after a frame, waiting for what its width calls for (its next form, say), which is
   * done in slices: its width and overflow as read, and the typesetting they were read of.
   */
  widthsRead: new Map<HTMLElement, WidthRead>(),
  /** Chosen among several forms by measuring: chosen again when the fonts change. */
  measured: new Set<HTMLElement>(),
  /** With one form: only whether it must scroll can change. */
  singles: new Set<HTMLElement>(),
  /** Patched formulas whose MathML still shows older numbers than their HTML. */
  staleMathml: new Set<Slots>(),
};

/**
 * What a readout should show now: the value waiting to be typeset, if one is (taken from its
 * queue, as it is typeset now), else what it shows.
 */
export function latest(element: HTMLElement, last: Typeset): Job {
  const job = readouts.pending.get(element) ?? readouts.hidden.get(element);
  if (!job) return last;
  readouts.pending.delete(element);
  readouts.hidden.delete(element);
  return job;
}

/** The form a readout shows now (0 if it has none yet). */
export const formShown = (element: Element): number => readouts.typeset.get(element)?.form ?? 0;

/** Marks a readout as waiting (`data-pending`: what tests and the print stylesheet see). */
export function markWaiting(element: HTMLElement): void {
  if (element.dataset.pending === undefined) element.dataset.pending = '';
}

/**
 * The window event a panel's part fires when it leaves the page (panels/index.ts): whatever
 * bookkeeping still holds its formulas lets them go, so that a removed panel's nodes can be
 * collected (issue 42: 8 rotation panels added and removed three times had kept 87,602 nodes).
 */
export const PANEL_REMOVED_EVENT = 'perspective-lab:panel-removed';

/**
 * Forgets every readout that is off the page in the registry's lists (not `arrivals`: a panel
 * under construction typesets before its root is attached, and its first typesetting is due).
 */
export function forgetDetached(): void {
  for (const list of [
    readouts.pending,
    readouts.hidden,
    readouts.narrowed,
    readouts.unmeasured,
    readouts.widthsRead,
    readouts.measured,
    readouts.singles,
  ])
    for (const element of [...list.keys()]) if (!element.isConnected) list.delete(element);
}
