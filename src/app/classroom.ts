/**
 * Classroom use of index.html: the guided tour (W1–W15) and presentation mode — full screen,
 * large type, thick lines, high contrast, driven from the keyboard (← → step, Space plays,
 * P presents, Esc leaves).
 */
import type { PerspectiveLabElement } from '../embed/element';
import { TOUR, stepState } from './tour';

export function setUpClassroom(el: PerspectiveLabElement, bar: HTMLElement): void {
  let index = -1;
  const title = bar.querySelector<HTMLElement>('[data-tour="title"]')!;
  const text = bar.querySelector<HTMLElement>('[data-tour="text"]')!;
  const counter = bar.querySelector<HTMLElement>('[data-tour="counter"]')!;
  const prev = bar.querySelector<HTMLButtonElement>('[data-tour="prev"]')!;
  const next = bar.querySelector<HTMLButtonElement>('[data-tour="next"]')!;
  const present = bar.querySelector<HTMLButtonElement>('[data-tour="present"]')!;
  // What Space does, as a button for a finger: shown on the steps that play something.
  const playButton = bar.querySelector<HTMLButtonElement>('[data-tour="play"]');
  // On a touch screen the card speaks of taps, not keys.
  if (index < 0 && typeof matchMedia === 'function' && matchMedia('(any-pointer: coarse)').matches)
    text.textContent =
      'Tap ▶ to start; ◀ and ▶ step, Play runs what a step shows, Present fills the screen.';
  // The card starts folded to a small bar and unfolds when the tour starts; the teacher folds
  // and unfolds it at will.
  const fold = bar.querySelector<HTMLButtonElement>('[data-tour="fold"]');
  const setFolded = (folded: boolean): void => {
    bar.classList.toggle('folded', folded);
    if (!fold) return;
    fold.setAttribute('aria-expanded', String(!folded));
    fold.textContent = folded ? '▴ More' : '▾ Less';
  };
  let started = false;
  fold?.addEventListener('click', () => setFolded(!bar.classList.contains('folded')));
  // The index of W1–W15: any step, directly.
  const index_ = bar.querySelector<HTMLSelectElement>('[data-tour="index"]');
  if (index_) {
    index_.replaceChildren(new Option('All the worked examples…', ''));
    TOUR.forEach((step, i) => index_.append(new Option(`${step.id}: ${step.title}`, String(i))));
    index_.addEventListener('change', () => {
      if (index_.value !== '') go(Number(index_.value));
    });
  }

  const go = (i: number): void => {
    index = Math.max(0, Math.min(TOUR.length - 1, i));
    if (!started) {
      started = true;
      setFolded(false);
    }
    const step = TOUR[index]!;
    try {
      el.setState(stepState(step));
    } catch (e) {
      // An authored step the store refuses (tests/app keep them valid): say so, keep the state.
      console.error(`tour ${step.id}: ${e instanceof Error ? e.message : String(e)}`);
    }
    // The lab's parts load as they near the screen; a step may point at one further down.
    const at = index;
    void el.whenLoaded().then(() => {
      if (index !== at) return;
      if (step.before) {
        const root = el.shadowRoot!;
        const details = root.querySelector<HTMLDetailsElement>('.rotation-panel details.figures');
        if (details) details.open = true;
        root
          .querySelector<HTMLButtonElement>(`.rotation-panel [data-figure="${step.before}"]`)
          ?.click();
      }
      requestAnimationFrame(() => el.spotlight(step.target, step.slide));
    });
    title.textContent = `${step.id}: ${step.title}`;
    text.textContent = step.text;
    counter.textContent = `${index + 1} / ${TOUR.length}`;
    if (index_) index_.value = String(index);
    prev.disabled = index === 0;
    next.disabled = index === TOUR.length - 1;
    if (playButton) playButton.hidden = !step.play;
    bar.dataset.step = step.id;
    history.replaceState(null, '', `${location.pathname}${location.search}#tour=${step.id}`);
  };
  const play = (): void => {
    const step = TOUR[index];
    const button = step?.play ? el.shadowRoot?.querySelector<HTMLButtonElement>(step.play) : null;
    if (button) button.click();
    else go(index + 1);
  };
  const togglePresent = (on = !document.body.classList.contains('present')): void => {
    document.body.classList.toggle('present', on);
    el.toggleAttribute('present', on);
    present.setAttribute('aria-pressed', String(on));
    if (on && !document.fullscreenElement)
      document.documentElement.requestFullscreen?.().catch(() => {});
    if (!on && document.fullscreenElement) document.exitFullscreen?.().catch(() => {});
    if (index < 0) go(0);
    else pointAgain();
  };
  /**
   * Points at the step's target again once the page is laid out anew (presentation's large
   * type, the formulas' forms chosen again): where it was scrolled to before is stale then.
   */
  const pointAgain = (): void => {
    const at = index;
    void el.whenSettled().then(() => {
      if (index === at && at >= 0) el.spotlight(TOUR[at]!.target, TOUR[at]!.slide);
    });
  };
  window.addEventListener('resize', () => {
    if (index >= 0) pointAgain();
  });

  prev.addEventListener('click', () => go(index - 1));
  playButton?.addEventListener('click', () => play());
  next.addEventListener('click', () => go(index + 1));
  present.addEventListener('click', () => togglePresent());
  document.addEventListener('fullscreenchange', () => {
    if (!document.fullscreenElement && document.body.classList.contains('present'))
      togglePresent(false);
  });
  // The one single-letter shortcut (P) can be turned off (WCAG 2.1.4); the choice is kept.
  const letters = bar.querySelector<HTMLInputElement>('[data-tour="letters"]');
  const LETTERS_KEY = 'perspective-lab:letter-shortcuts';
  try {
    if (letters && localStorage.getItem(LETTERS_KEY) === 'off') letters.checked = false;
  } catch {
    // Storage may be unavailable (a private window, a sandboxed frame): the default stays.
  }
  letters?.addEventListener('change', () => {
    try {
      localStorage.setItem(LETTERS_KEY, letters.checked ? 'on' : 'off');
    } catch {
      // As above.
    }
  });
  document.addEventListener('keydown', (e) => {
    // Keys meant for something focused are not the tour's: a field, a button (Space and Enter
    // press it), a link, a 3-D view or any other control that takes keys.
    if (e.defaultPrevented) return;
    const owner = e
      .composedPath()
      .find(
        (n): n is Element =>
          n instanceof Element &&
          (n.matches(
            'input, select, textarea, button, a[href], summary, canvas, [role="application"], [role="slider"], [role="button"], [tabindex]:not([tabindex="-1"])',
          ) ||
            (n instanceof HTMLElement && n.isContentEditable)),
      );
    // Escape always leaves presentation; the tour bar's own buttons let ← → step the tour.
    const leaving = e.key === 'Escape' && document.body.classList.contains('present');
    const ownBar = owner && bar.contains(owner) && e.key !== ' ' && e.key !== 'Enter';
    if (owner && !leaving && !ownBar) return;
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    if ((e.key === 'p' || e.key === 'P') && letters && !letters.checked) return;
    if (e.key === 'ArrowRight' || e.key === 'PageDown') go(index + 1);
    else if (e.key === 'ArrowLeft' || e.key === 'PageUp') go(index - 1);
    else if (e.key === ' ' && index >= 0) play();
    else if (e.key === 'p' || e.key === 'P') togglePresent();
    else if (e.key === 'Escape' && document.body.classList.contains('present'))
      togglePresent(false);
    else return;
    e.preventDefault();
  });

  // The card's height, kept free at the bottom of the page's scrolling (app.css).
  const space = (): void =>
    document.documentElement.style.setProperty('--tour-space', `${bar.offsetHeight + 12}px`);
  if (typeof ResizeObserver !== 'undefined') new ResizeObserver(space).observe(bar);
  space();

  // A #tour= link opens its step; one pasted into the address bar of the open page does too.
  const fromHash = (): number => {
    const id = /tour=([\w-]+)/.exec(location.hash)?.[1];
    return TOUR.findIndex((s) => s.id === id);
  };
  window.addEventListener('hashchange', () => {
    const to = fromHash();
    if (to >= 0 && to !== index) go(to);
  });
  const start = fromHash();
  if (start >= 0) go(start);
}
