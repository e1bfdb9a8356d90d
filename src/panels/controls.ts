/**
 * Form controls that speak to a store. A field never throws: a bad value shows a message
 * beside the field and the last valid state stays. While a field has focus, updates from the
 * store do not overwrite what the learner is typing.
 */
import type { EulerFrame, EulerOrder } from '../core';
import { EULER_ORDERS } from '../core';
import type { LabStore } from '../state';
import { inNextFrame, noteChange, pace } from '../render/pace';
import { onPageEvent } from '../render/pageEvents';
import { h, setAttr, setText } from './panel';
import { touchSlider } from './touchSlider';
import { rangeMessage } from '../state';

let nextId = 0;
const uid = (prefix: string): string => `${prefix}-${++nextId}`;

export interface Control {
  readonly element: HTMLElement;
  /** Shows the store's current value (unless the learner is typing in it). */
  update(): void;
}

/**
 * Runs a state change; on a RangeError (validation saying no), shows its message and returns
 * false. Any other error is a bug and goes on to the page's error handler.
 */
export function attempt(change: () => void, show: (message: string | null) => void): boolean {
  try {
    change();
    show(null);
    return true;
  } catch (e) {
    show(rangeMessage(e));
    return false;
  }
}

export interface NumberFieldOptions {
  readonly label: string;
  readonly name: string;
  readonly get: () => number;
  /** Applies a value (may throw RangeError). */
  readonly set: (value: number | string) => void;
  readonly format?: (value: number) => string;
  /** A slider beside the field, with these bounds. */
  readonly slider?: { readonly min: number; readonly max: number; readonly step: number };
  readonly unit?: string;
}

/**
 * A field's input as a finite number (a slider's number, or text): a RangeError naming the
 * field for an empty or unreadable one.
 */
export function numberInput(x: number | string, label: string): number {
  const value = typeof x === 'number' ? x : Number(String(x).trim());
  if (String(x).trim() === '' || !Number.isFinite(value))
    throw new RangeError(`${label}: expected a number`);
  return value;
}

/**
 * A one-number field's text as a number: a decimal comma, as much of Europe writes it, reads as
 * a decimal point ("3,5" is 3.5; "1,000.5" is not a number). A RangeError naming the field for
 * an empty or unreadable one.
 */
export function fieldNumber(text: string, label: string): number {
  const t = text.trim().replace(/^−/, '-');
  const value = Number(/^[+-]?\d*,\d+$/.test(t) ? t.replace(',', '.') : t);
  if (t === '' || !Number.isFinite(value))
    throw new RangeError(`${label}: expected a number, got "${text.trim().slice(0, 24)}"`);
  return value;
}

/**
 * A message about a field's value, said of the field: the store names the state key a value
 * went to (`angles: …`), which the learner never typed; the field's own label replaces it.
 */
export function fieldMessage(label: string, message: string): string {
  if (message.startsWith(`${label}:`)) return message;
  const m = /^[A-Za-z]+: (.*)$/s.exec(message);
  return `${label}: ${m ? m[1] : message}`;
}

/**
 * The shortest time between two writes of a field while its value keeps changing; it is
 * written on the readouts' beat (render/pace.ts), in the same frames as they are.
 */
export const FIELD_INTERVAL_MS = 100;

/** A labelled number field, optionally with a slider, and a message line for bad input. */
export function numberField(o: NumberFieldOptions): Control {
  const id = uid(o.name);
  const format = o.format ?? ((x: number) => String(Number(x.toFixed(6))));
  const input = h('input', {
    id,
    type: 'text',
    inputmode: 'decimal',
    autocomplete: 'off',
    spellcheck: 'false',
    name: o.name,
    'data-field': o.name,
    // An angle with a slider (−180° to 360°) shows up to 11 characters ("-110.682970"): its
    // field holds them all.
    ...(o.unit === '°' && o.slider ? { class: 'angle' } : {}),
  });
  const message = h('span', {
    class: 'field-message',
    role: 'alert',
    id: `${id}-message`,
    'data-message-for': o.name,
  });
  input.setAttribute('aria-describedby', message.id);
  /** The unit as a screen reader should say it. */
  const unitWords = o.unit === '°' ? 'degrees' : (o.unit ?? '');
  const valueText = (v: number): string => `${format(v)}${unitWords ? ` ${unitWords}` : ''}`;
  const show = (m: string | null): void => {
    setText(message, m ?? '');
    setAttr(input, 'aria-invalid', m ? 'true' : 'false');
  };
  const label = h('label', { for: id }, o.label);
  const parts: Node[] = [label];
  let slider: HTMLInputElement | undefined;
  if (o.slider) {
    slider = h('input', {
      type: 'range',
      min: String(o.slider.min),
      max: String(o.slider.max),
      step: String(o.slider.step),
      'aria-label': o.label,
      'aria-describedby': `${id}-message`,
      'data-slider': o.name,
    });
    slider.addEventListener('input', () => {
      attempt(() => o.set(Number(slider!.value)), show);
      slider!.setAttribute('aria-valuetext', valueText(o.get()));
    });
    parts.push(touchSlider(slider));
  }
  parts.push(input);
  if (o.unit) parts.push(h('span', { class: 'unit', 'aria-hidden': 'true' }, o.unit));
  const row = h('div', { class: 'field' }, ...parts, message);
  /** The note that the last valid value was put back, and that value. */
  let kept: { value: number; message: string } | null = null;
  /** What the learner typed that could not be applied, and why (null once a value applies). */
  let refused: { text: string; message: string } | null = null;
  const say = (m: string | null): void => show(m === null ? null : fieldMessage(o.label, m));
  input.addEventListener('input', () => {
    const text = input.value;
    kept = null;
    const ok = attempt(() => o.set(fieldNumber(text, o.label)), say);
    refused = ok ? null : { text, message: message.textContent ?? '' };
  });
  // Leaving a field shows its value (the last valid one) at once, whatever the pace; if what was
  // typed could not be applied, the field says that it put the last valid value back.
  const leave = (): void => {
    const was = refused;
    refused = null;
    if (was)
      kept = {
        value: o.get(),
        message: `${fieldMessage(o.label, was.message)} — kept ${valueText(o.get())}, the last valid value.`,
      };
    write(true);
  };
  input.addEventListener('change', () => afterPress(leave));
  input.addEventListener('blur', () => afterPress(leave));
  input.addEventListener('keydown', (e) => {
    if (e.key !== 'ArrowUp' && e.key !== 'ArrowDown') return;
    e.preventDefault();
    const step = (o.slider?.step ?? 1) * (e.shiftKey ? 10 : 1) * (e.key === 'ArrowUp' ? 1 : -1);
    attempt(() => o.set(o.get() + step), show);
    input.value = format(o.get());
  });
  // While the value keeps changing (a drag), the field is written at most every
  // FIELD_INTERVAL_MS, and once more, exactly, when the changes stop.
  let written = -Infinity;
  const write = (atOnce = false): void => {
    const now = performance.now();
    if (!atOnce && pace.wait(written, now, FIELD_INTERVAL_MS) > 0) {
      // Looked at again in the next frame, with the readouts: while the changes flow it waits
      // for its frames, and once they stop the last value is written at the next beat.
      inNextFrame(later);
      return;
    }
    written = now;
    pace.wrote(now);
    const v = o.get();
    // Values are written only when they differ (see selectField).
    const text = format(v);
    const position = String(v);
    if (slider) setAttr(slider, 'aria-valuetext', valueText(v));
    if (slider && document.activeElement !== slider && slider.value !== position)
      slider.value = position;
    if (!isFocused(input)) {
      if (input.value !== text) input.value = text;
      // The note that a refused value was put back stays until the value changes.
      if (kept && kept.value !== v) kept = null;
      show(kept?.message ?? null);
    } else if (slider && slider.value !== position) slider.value = position;
  };
  const later = (): void => write();
  const control: Control = {
    element: row,
    update() {
      noteChange();
      write();
    },
  };
  return control;
}

// Whether a pointer is pressed anywhere on the page. A field that loses focus to a press puts
// its last valid value back and drops its message only once the press is over: done at once,
// the message's line would vanish under the pointer and the button pressed would move away
// before the release, losing the click.
let pressed = false;
onPageEvent('window', 'pointerdown', () => (pressed = true), true);
onPageEvent('window', 'pointerup', () => (pressed = false), true);
onPageEvent('window', 'pointercancel', () => (pressed = false), true);

/** Runs `then` now, or, while a pointer is pressed, just after its release and click. */
function afterPress(then: () => void): void {
  if (!pressed) return then();
  const done = (): void => {
    window.removeEventListener('pointerup', done, true);
    window.removeEventListener('pointercancel', done, true);
    setTimeout(then, 0);
  };
  window.addEventListener('pointerup', done, true);
  window.addEventListener('pointercancel', done, true);
}

function isFocused(el: HTMLElement): boolean {
  const root = el.getRootNode() as Document | ShadowRoot;
  return root.activeElement === el;
}

export interface SelectOptions<T extends string> {
  readonly label: string;
  readonly name: string;
  readonly options: readonly (readonly [T, string])[];
  readonly get: () => T;
  readonly set: (value: T) => void;
  readonly report?: (message: string | null) => void;
}

/** A labelled select. */
export function selectField<T extends string>(o: SelectOptions<T>): Control {
  const id = uid(o.name);
  const select = h('select', { id, name: o.name, 'data-field': o.name });
  for (const [value, text] of o.options) select.append(h('option', { value }, text));
  select.addEventListener('change', () =>
    attempt(() => o.set(select.value as T), o.report ?? (() => {})),
  );
  const row = h('div', { class: 'field' }, h('label', { for: id }, o.label), select);
  return {
    element: row,
    update() {
      // Only a change is written: setting a form control's value, even to the same value, makes
      // Chromium's autofill look over the page's form controls in a task of its own.
      const v = o.get();
      if (select.value !== v) select.value = v;
    },
  };
}

/** A group of toggle buttons (one pressed), e.g. the representation being edited. */
export function segmented<T extends string>(o: SelectOptions<T>): Control {
  const group = h('div', { class: 'segmented', role: 'group', 'aria-label': o.label });
  const buttons = o.options.map(([value, text]) => {
    const b = h(
      'button',
      { type: 'button', 'data-value': value, 'data-field': `${o.name}:${value}` },
      text,
    );
    b.addEventListener('click', () => attempt(() => o.set(value), o.report ?? (() => {})));
    group.append(b);
    return b;
  });
  return {
    element: group,
    update() {
      const v = o.get();
      for (const b of buttons) setAttr(b, 'aria-pressed', String(b.dataset.value === v));
    },
  };
}

/**
 * The Euler order and frame selects shared by the rotation and gimbal panels. `alsoEuler` makes
 * a change of either switch the representation being edited to Euler angles (the gimbal's way).
 */
export function orderAndFrame(
  store: LabStore,
  report: (m: string | null) => void,
  alsoEuler = false,
): [Control, Control] {
  const extra = alsoEuler ? ({ mode: 'euler' } as const) : {};
  return [
    selectField<EulerOrder>({
      label: 'Order (as applied)',
      name: 'order',
      options: EULER_ORDERS.map((o) => [o, o] as const),
      get: () => store.state.order,
      set: (order) => store.setState({ order, ...extra }),
      report,
    }),
    selectField<EulerFrame>({
      label: 'Axes',
      name: 'frame',
      options: [
        ['extrinsic', 'global (extrinsic)'],
        ['intrinsic', 'the t’s own (intrinsic)'],
      ],
      get: () => store.state.frame,
      set: (frame) => store.setState({ frame, ...extra }),
      report,
    }),
  ];
}

/** A checkbox with its label beside it (`.field.check`): the element, and the input to listen to. */
export function checkField(o: { label: string; name: string; checked?: boolean }): {
  element: HTMLElement;
  input: HTMLInputElement;
} {
  const input = h('input', {
    type: 'checkbox',
    id: uid(o.name),
    'data-field': o.name,
    ...(o.checked ? { checked: '' } : {}),
  });
  const element = h('div', { class: 'field check' }, input, h('label', { for: input.id }, o.label));
  return { element, input };
}
