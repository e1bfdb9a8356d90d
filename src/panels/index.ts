/**
 * The panels by name (embed-api.md), each loaded on first use: an article that embeds one airy
 * panel downloads neither three.js nor the other panels' code. `lab` is every panel, linked; its
 * parts load as they near the screen (or all at once, through `loadAll`, for a tour or a print).
 */
import type { PanelName } from '../state';
import { PANEL_NAMES } from '../state';
import type { Panel, PanelContext, PanelFactory } from './panel';
import { h, whileVisible } from './panel';
import { forgetPlaceholder, placeholderContent, reserveHeight } from './placeholder';
import { trackDue, whenSettledWithin } from '../render/settle';
import { PANEL_REMOVED_EVENT } from '../render/katexReadouts';

export type { Panel, PanelContext, PanelFactory } from './panel';
export { default as panelCss } from './styles.css?inline';

/** A panel that may still be loading: `loaded` settles once every part of it has mounted. */
export interface LoadingPanel extends Panel {
  readonly loaded: Promise<void>;
  /** Loads whatever is still waiting to be near the screen. */
  loadAll(): Promise<void>;
}

/** The panel of `factory`, updating only while near the screen (see `whileVisible`). */
const visibleOnly =
  (factory: PanelFactory): PanelFactory =>
  (context) => {
    const before = context.container.lastElementChild;
    const panel = factory(context);
    const root = context.container.lastElementChild;
    return root && root !== before ? whileVisible(panel, root) : panel;
  };

type Loader = () => Promise<PanelFactory>;

/**
 * The `::part` names of the styling API (docs/element-reference.md), given to a panel's main
 * parts once it has mounted.
 */
const PARTS: readonly (readonly [string, string])[] = [
  ['.panel', 'panel'],
  ['.controls', 'controls'],
  ['.view3d', 'view'],
  ['.picture-svg', 'picture'],
  ['.readouts, .readout', 'readouts'],
  ['figure.plot', 'plot'],
];

function nameParts(root: Element): void {
  for (const [selector, name] of PARTS)
    for (const el of root.querySelectorAll(selector)) el.setAttribute('part', name);
}

const LOADERS: Readonly<Record<Exclude<PanelName, 'lab'>, Loader>> = {
  rotation: () => import('./rotation/rotationPanel').then((m) => m.createRotationPanel),
  gimbal: () => import('./gimbal/gimbalPanel').then((m) => m.createGimbalPanel),
  compose: () => import('./compose/composePanel').then((m) => m.createComposePanel),
  q8: () => import('./q8/q8Panel').then((m) => m.createQ8Panel),
  scene: () => import('./scene/scenePanel').then((m) => m.createScenePanel),
  picture: () => import('./picture/picturePanel').then((m) => m.createPicturePanel),
  airy: () => import('./airy/airyPanel').then((m) => m.createAiryPanel),
  camera: () => import('./camera/cameraPanel').then((m) => m.createCameraPanel),
  projective: () => import('./projective/projectivePanel').then((m) => m.createProjectivePanel),
};

/** The lab's parts: every panel, in PANEL_NAMES' order (§3, §2 and §2 turned round, §4). */
const LAB_PARTS = PANEL_NAMES.filter((n): n is Exclude<PanelName, 'lab'> => n !== 'lab');

/**
 * The longest a mounted panel waits behind its placeholder for its own first typesetting to
 * finish: a safety net only (in a tab in the background, what waits for a frame finishes when
 * the tab is shown again, and the panel with it).
 */
const REVEAL_AFTER_MS = 30_000;

/** How far below the screen a part of the lab starts loading. */
const LAB_MARGIN = '600px 0px';

/**
 * One part of a panel: a placeholder that loads its code when asked, then mounts the panel in
 * its place. Failures to load are reported, never thrown.
 */
function part(
  name: Exclude<PanelName, 'lab'>,
  context: PanelContext,
): LoadingPanel & {
  readonly slot: HTMLElement;
  start(): Promise<void>;
} {
  // A form of its own, never submitted: Chromium's autofill looks over every form control in
  // a changed control's form (all of the page's that belong to no form) in a task after each
  // change; in its own form a panel's field costs what the panel holds, however many panels
  // the page has (on twenty panels, ~20 ms a frame less while the t was turned).
  const slot = h(
    'form',
    { class: 'part', 'data-part': name, 'aria-busy': 'true', novalidate: '' },
    placeholderContent(name),
  );
  // Enter in a field submits a form that has one text field or a submit button: never here.
  slot.addEventListener('submit', (e) => e.preventDefault());
  context.container.append(slot);
  const reserved = reserveHeight(slot, name);
  let panel: Panel | null = null;
  let destroyed = false;
  let started: Promise<void> | null = null;
  let done!: () => void;
  const loaded = new Promise<void>((r) => (done = r));
  // Loading, and until shown whole, the part is work due (settle.ts).
  let loading = false;
  const untrack = trackDue(() => loading);
  const load = (): Promise<void> =>
    LOADERS[name]()
      .then((factory) => {
        if (destroyed) return;
        // The panel mounts behind its placeholder and shows itself whole once its first
        // typesetting (done in slices) is over: nothing inside it moves on the reader's screen.
        const cover = slot.firstElementChild;
        slot.classList.add('settling');
        panel = visibleOnly(factory)({ ...context, container: slot });
        nameParts(slot);
        panel.update();
        return whenSettledWithin(slot, REVEAL_AFTER_MS).then(() => {
          if (destroyed) return;
          if (cover) forgetPlaceholder(cover);
          cover?.remove();
          slot.classList.remove('settling');
          slot.removeAttribute('aria-busy');
          const content = slot.lastElementChild;
          if (content) reserved.releaseWhenFilled(content);
          else reserved.release();
        });
      })
      .catch((e: unknown) => {
        forgetPlaceholder(slot);
        reserved.release();
        slot.classList.remove('settling');
        slot.removeAttribute('aria-busy');
        slot.textContent = '';
        slot.append(
          h(
            'p',
            { class: 'placeholder' },
            `This part could not load (${e instanceof Error ? e.message : String(e)}). Reload the page to try again.`,
          ),
        );
      })
      .finally(() => {
        loading = false;
        done();
      });
  const start = (): Promise<void> => {
    if (!started) {
      loading = true;
      started = load();
    }
    return started;
  };
  return {
    slot,
    loaded,
    start,
    loadAll: start,
    update: () => panel?.update(),
    destroy() {
      destroyed = true;
      loading = false;
      untrack();
      reserved.release();
      forgetPlaceholder(slot);
      panel?.destroy();
      slot.remove();
      // What the typesetting still holds of it is let go (render/katexReadouts.ts).
      window.dispatchEvent(new Event(PANEL_REMOVED_EVENT));
    },
  };
}

/** Mounts one panel by name; the lab's parts load as they near the screen. */
export function mountPanel(name: PanelName, context: PanelContext): LoadingPanel {
  if (name !== 'lab') {
    const p = part(name, context);
    void p.start();
    return p;
  }
  const parts = LAB_PARTS.map((n) => part(n, context));
  const observer =
    typeof IntersectionObserver === 'undefined'
      ? null
      : new IntersectionObserver(
          (entries) => {
            for (const e of entries) {
              if (!e.isIntersecting) continue;
              observer?.unobserve(e.target);
              void parts.find((p) => p.slot === e.target)?.start();
            }
          },
          { rootMargin: LAB_MARGIN },
        );
  if (observer) for (const p of parts) observer.observe(p.slot);
  else for (const p of parts) void p.start();
  const loadAll = (): Promise<void> => Promise.all(parts.map((p) => p.start())).then(() => {});
  window.addEventListener('beforeprint', loadAll);
  return {
    loaded: Promise.all(parts.map((p) => p.loaded)).then(() => {}),
    loadAll,
    update: () => parts.forEach((p) => p.update()),
    destroy() {
      observer?.disconnect();
      window.removeEventListener('beforeprint', loadAll);
      parts.forEach((p) => p.destroy());
    },
  };
}
