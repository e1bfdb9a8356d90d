/**
 * index.html: the whole lab (or one panel, `?panel=NAME`) with its state in the URL, so the
 * address bar is always a link to what is on screen. In an iframe it posts its height and
 * state to the parent page.
 */
import { definePerspectiveLab } from '../embed/element';
import type { PerspectiveLabElement } from '../embed/element';
import type { LabState } from '../state';
import { PANEL_NAMES, originOf, queryFromState, readQuery } from '../state';
import { setUpClassroom } from './classroom';
import { followLinkTargets } from './linkTarget';

definePerspectiveLab();

const { panel, input, unknown, repeated, parent } = readQuery(location.search);
/** Where the framed lab posts its state and height: the embed's `parent`, else any page. */
const parentOrigin = parent === null ? '*' : (originOf(parent) ?? '*');
const panelName = (PANEL_NAMES as readonly string[]).includes(panel) ? panel : 'lab';
const el = document.createElement('perspective-lab') as PerspectiveLabElement;
el.setAttribute('panel', panelName);
el.id = 'lab';
document.querySelector('main')!.append(el);

const problems = el.applyText(input);
const notes: string[] = [];
if (panel !== panelName)
  notes.push(`panel: expected one of ${PANEL_NAMES.join(', ')}, got "${panel.slice(0, 32)}"`);
if (unknown.length)
  notes.push(`ignored unknown keys in the link: ${unknown.map((k) => k.slice(0, 24)).join(', ')}`);
if (repeated.length)
  notes.push(`keys given more than once in the link; the last is used: ${repeated.join(', ')}`);
if (parent !== null && !originOf(parent))
  notes.push(
    `parent: expected an origin such as https://example.org, got "${parent.slice(0, 40)}"`,
  );
const note = document.getElementById('link-note');
if (note && (notes.length || problems.length))
  note.textContent = [...notes, ...problems].join(' · ');

const inFrame = window.parent !== window;
const tourBar = document.getElementById('tour');
if (tourBar && panelName === 'lab' && !inFrame) setUpClassroom(el, tourBar);
else tourBar?.remove();
if (panelName !== 'lab') {
  document.body.classList.add('single');
  const heading = document.querySelector('header.site h1');
  const title = `Perspective Lab: the ${panelName} panel`;
  if (heading) heading.textContent = title;
  document.title = title;
}

function writeUrl(state: LabState): void {
  const query = queryFromState(state, panelName);
  history.replaceState(null, '', `${location.pathname}${query ? `?${query}` : ''}${location.hash}`);
  if (inFrame) window.parent.postMessage({ type: 'perspective-lab:state', state }, parentOrigin);
}

/**
 * The address follows the state once it has been still for URL_QUIET_MS: a drag changes the
 * state every frame, and every history.replaceState costs the browser real work (Chromium
 * slows, then refuses, a page that calls it too often). The link is always the latest state.
 */
const URL_QUIET_MS = 200;
let urlTimer = 0;
const writeSoon = (): void => {
  clearTimeout(urlTimer);
  urlTimer = window.setTimeout(() => {
    urlTimer = 0;
    writeUrl(el.state);
  }, URL_QUIET_MS);
};
const writeNow = (): void => {
  if (!urlTimer) return;
  clearTimeout(urlTimer);
  urlTimer = 0;
  writeUrl(el.state);
};
el.addEventListener('statechange', writeSoon);
if (panelName === 'lab' && !inFrame)
  followLinkTargets(el, input.preset, (hash) =>
    history.replaceState(null, '', `${location.pathname}${location.search}${hash}`),
  );
// Leaving, or copying the link from a hidden tab: write what is pending first.
addEventListener('pagehide', writeNow);
document.addEventListener('visibilitychange', writeNow);
writeUrl(el.state);

if (inFrame) {
  // The height of the content itself, so the frame shrinks as well as grows: the document's
  // scrollHeight never falls below the frame's own height.
  let last = -1;
  const post = (): void => {
    const body = document.body;
    const cs = getComputedStyle(body);
    const height = Math.ceil(
      body.getBoundingClientRect().height + parseFloat(cs.marginTop) + parseFloat(cs.marginBottom),
    );
    if (height !== last) {
      last = height;
      window.parent.postMessage({ type: 'perspective-lab:height', height }, parentOrigin);
    }
  };
  // Once the panel's code has loaded: a height while it loads would be the placeholder's.
  void el.whenLoaded().then(() => {
    new ResizeObserver(post).observe(document.body);
    post();
  });
}
