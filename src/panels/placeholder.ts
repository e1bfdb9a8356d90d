/**
 * A part still loading: it already holds the height its panel will have at its width and the
 * panel's outline (title and section headings), so that nothing on the page moves when the
 * panel's code arrives, and find-in-page, a screen reader's list of headings and a link to a
 * part all find it before it has loaded. The heights and outlines are measured from the built
 * panels by `npm run placeholders` (placeholderTable.ts); a browser test checks them.
 */
import { h } from './panel';
import { PLACEHOLDERS } from './placeholderTable';
import type { FirstPictureEntry } from './firstPicture';
import { FIRST_PICTURES, firstPictureElement } from './firstPicture';

/** The container widths measured, in px (the part's own width, inside the element's border). */
export const FIRST_WIDTH = 240;
export const LAST_WIDTH = 1400;
export const WIDTH_STEP = 10;

export function measuredWidths(): number[] {
  const out: number[] = [];
  for (let w = FIRST_WIDTH; w <= LAST_WIDTH; w += WIDTH_STEP) out.push(w);
  return out;
}

/** What the table holds of one panel kind. */
export interface PanelOutline {
  readonly title: string;
  readonly headings: readonly string[];
  /** The part widths measured, ascending: `measuredWidths()` and more where the height jumps. */
  readonly widths: readonly number[];
  /** The part's height at each of `widths`. */
  readonly heights: readonly number[];
  /**
   * The same on a touch screen (`any-pointer: coarse`), whose controls are 44 px tall: its
   * widths measured and its heights there.
   */
  readonly coarse?: { readonly widths: readonly number[]; readonly heights: readonly number[] };
}

/** Whether the page is on a touch screen, as the panels' styles see it (styles.css). */
const coarse = (): boolean =>
  typeof matchMedia === 'function' && matchMedia('(any-pointer: coarse)').matches;

/**
 * The height a part of `kind` will have at `width` px, interpolated between the widths
 * measured (held at the ends beyond them), on a touch screen or not (`touch`, by default as the
 * page is); null for a kind the table does not know.
 */
export function expectedHeight(
  kind: string,
  width: number,
  touch: boolean = coarse(),
): number | null {
  const outline = PLACEHOLDERS[kind];
  const table = touch && outline?.coarse ? outline.coarse : outline;
  if (!table?.heights.length || !(width > 0)) return null;
  const { widths, heights } = table;
  if (width <= widths[0]!) return heights[0]!;
  const i = widths.findIndex((w) => w >= width);
  if (i < 0) return heights[heights.length - 1]!;
  const w0 = widths[i - 1]!;
  const f = (width - w0) / (widths[i]! - w0);
  return Math.round(heights[i - 1]! * (1 - f) + heights[i]! * f);
}

/**
 * The placeholder's content: the panel's title and headings as real headings (muted, in the
 * panel's own type), a light picture of its first state (firstPicture.ts) in a box of the
 * picture's shape, and a line saying it is loading.
 */
export function placeholderContent(kind: string): HTMLElement {
  const outline = PLACEHOLDERS[kind];
  const box = h('div', { class: 'placeholder' });
  if (outline) {
    const picture = FIRST_PICTURES[kind];
    box.append(
      h('header', { class: 'panel-head' }, h('h2', {}, outline.title)),
      ...(picture ? [pictureBox(picture)] : []),
      h('p', { class: 'loading-line' }, 'Loading…'),
      h(
        'ul',
        { class: 'outline', 'aria-label': 'In this part' },
        ...outline.headings.map((t) => h('li', {}, h('h3', {}, t))),
      ),
    );
  } else box.append('Loading…');
  return box;
}

/** Runs `task` when the browser is idle (within a second at the latest), or soon where it cannot say. */
function whenIdle(task: () => void): void {
  if (typeof requestIdleCallback === 'function') requestIdleCallback(task, { timeout: 1000 });
  else setTimeout(task, 0);
}

/** How near the screen a placeholder fetches its picture (a lab's far parts wait). */
const PICTURE_MARGIN = '150% 0px';

/** The boxes waiting to near the screen, and how each fetches its picture then. */
const waiting = new WeakMap<Element, () => void>();
let watcher: IntersectionObserver | null = null;

function watch(frame: Element, fetchPicture: () => void): void {
  if (typeof IntersectionObserver === 'undefined') return queueMicrotask(fetchPicture);
  watcher ??= new IntersectionObserver(
    (entries) => {
      for (const e of entries) {
        const fetch = waiting.get(e.target);
        if (!e.isIntersecting || !fetch) continue;
        watcher?.unobserve(e.target);
        waiting.delete(e.target);
        fetch();
      }
    },
    { rootMargin: PICTURE_MARGIN },
  );
  waiting.set(frame, fetchPicture);
  watcher.observe(frame);
}

/**
 * Stops watching the picture boxes in `placeholder` (it is leaving the page, its panel shown or
 * destroyed): a box never reached is not held on to.
 */
export function forgetPlaceholder(placeholder: Element): void {
  for (const frame of placeholder.querySelectorAll('.first-picture-box')) {
    waiting.delete(frame);
    watcher?.unobserve(frame);
  }
}

/**
 * The box the picture is drawn into: its shape held from the start (styles.css), so that the
 * lines below it do not move when it arrives; the picture itself fetched once the box nears the
 * screen. A picture that fails to load leaves the box empty.
 */
function pictureBox(picture: FirstPictureEntry): HTMLElement {
  const frame = h('div', {
    class: `first-picture-box ${picture.frame}`,
    'data-shape': picture.wide ? 'wide' : 'standard',
  });
  // Fetched, and drawn, when the page has a moment: never in the middle of a panel's mounting
  // or typesetting (on a slow network that moment comes long before the panel's code).
  watch(frame, () =>
    whenIdle(() => {
      picture
        .load()
        .then((p) =>
          whenIdle(() => {
            if (frame.isConnected) frame.append(firstPictureElement(p));
          }),
        )
        .catch(() => undefined);
    }),
  );
  return frame;
}

/** Slots waiting for their first height, set together in a microtask (one layout for all). */
const unreserved = new Map<HTMLElement, (width: number) => void>();

function reserveWaiting(): void {
  const read = [...unreserved].map(([slot, apply]) => ({
    apply,
    width: slot.isConnected ? slot.getBoundingClientRect().width : 0,
  }));
  unreserved.clear();
  for (const { apply, width } of read) if (width > 0) apply(width);
}

/**
 * Holds `slot` at the height its panel will have, following its width (a column narrowed, a
 * phone turned) until `release` is called. The first height is set before the next frame, from
 * the width the slot has then (the widths of every slot made in the same task read together):
 * a ResizeObserver's first report comes after a frame's layout, and a frame painted before it
 * would show the slot short, then grown.
 */
export function reserveHeight(
  slot: HTMLElement,
  kind: string,
): { release(): void; releaseWhenFilled(content: Element): void } {
  let released = false;
  const apply = (width: number): void => {
    const height = released ? null : expectedHeight(kind, width);
    if (height !== null) slot.style.minHeight = `${height}px`;
  };
  if (!unreserved.size) queueMicrotask(reserveWaiting);
  unreserved.set(slot, apply);
  const observer =
    typeof ResizeObserver === 'undefined'
      ? null
      : new ResizeObserver((entries) => {
          const entry = entries[entries.length - 1];
          if (entry) apply(entry.contentRect.width);
        });
  observer?.observe(slot);
  let filling: ResizeObserver | null = null;
  const release = (): void => {
    released = true;
    unreserved.delete(slot);
    observer?.disconnect();
    filling?.disconnect();
    removeEventListener('resize', release);
    slot.style.removeProperty('min-height');
  };
  return {
    release,
    /**
     * Keeps the height held until the panel's own content (`content`) has grown to it: a part
     * that lays itself out in steps (a picture drawn after a frame) moves nothing below it on the
     * way. A panel that stays shorter keeps the space until the window is resized.
     */
    releaseWhenFilled(content) {
      const held = parseFloat(slot.style.minHeight);
      if (typeof ResizeObserver === 'undefined' || !(held > 0)) return release();
      observer?.disconnect();
      filling = new ResizeObserver(() => {
        if (content.getBoundingClientRect().height >= held - FILLED_PX) release();
      });
      filling.observe(content);
      addEventListener('resize', release);
    },
  };
}

/** How close to the held height a panel's content counts as having filled it, px. */
const FILLED_PX = 4;
