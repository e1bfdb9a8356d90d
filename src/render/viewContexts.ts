/**
 * WebGL contexts of the views' own. A view on or near the screen draws straight into its canvas
 * through a renderer of its own, so no frame waits for a copy out of the shared renderer
 * (`drawImage` of a WebGL canvas stalls the page until the rasteriser is done, then reads the
 * pixels back). At most `MAX_CONTEXTS` are live on a page (browsers cap them at about 16, and
 * the solid pictures use the shared renderer besides): a view that needs one past the cap takes
 * it from the least recently drawn view off the screen, whose context is lost on purpose (and
 * restored when that view draws again); if every holder is on screen, the view draws through
 * the shared renderer instead, as every view does in the one-context mode (`contextMode`).
 *
 * Multisampling is asked for only on a real GPU: on a software rasteriser (SwiftShader,
 * llvmpipe), told by WEBGL_debug_renderer_info from a probe context made once and lost at once,
 * it costs about a fifth of every frame.
 */
import { WebGLRenderer } from 'three';
import { contextMode, onContextMode } from './contextMode';
import { counters } from './counters';

/** The most live contexts the views may hold at once. */
export const MAX_CONTEXTS = 8;

/** What a view tells the pool about itself. */
export interface ContextClient {
  /** On or near the screen: its context is not taken from it. */
  visible(): boolean;
  /** Its context was lost (true) or is back (false): pause with a message, or draw again. */
  lostChanged(lost: boolean): void;
  /** Its context was taken for another view, or the page went to one context: draw again. */
  released(): void;
}

interface Entry {
  readonly canvas: HTMLCanvasElement;
  renderer: WebGLRenderer | null;
  lose: WEBGL_lose_context | null;
  /** live: drawing; evicting → evicted: taken on purpose; restoring: being given back. */
  status: 'live' | 'evicting' | 'evicted' | 'restoring';
  /** Lost by the browser (not by us) and not yet restored. */
  lost: boolean;
  used: number;
}

/** A view's own renderer, or 'pending' while its context is being given back to it. */
export type OwnContext = { readonly renderer: WebGLRenderer; readonly lost: boolean } | 'pending';

const entries = new Map<ContextClient, Entry>();
let clock = 0;
let antialias: boolean | null = null;
let software = false;
let available = true;

/** True when the renderer's name is that of a software rasteriser. */
export function isSoftwareRenderer(name: string): boolean {
  return /swiftshader|llvmpipe|softpipe|software|basic render/i.test(name);
}

/** Whether contexts here should multisample: a probe context, once, says what the page runs on. */
export function wantAntialias(): boolean {
  if (antialias !== null) return antialias;
  let name = '';
  try {
    const gl = document.createElement('canvas').getContext('webgl2');
    if (gl) {
      const info = gl.getExtension('WEBGL_debug_renderer_info');
      name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
      gl.getExtension('WEBGL_lose_context')?.loseContext();
    }
  } catch {
    name = ''; // a browser that refuses the probe context: a renderer of unknown kind
  }
  software = isSoftwareRenderer(name);
  counters.software = software; // for diagnostics only
  antialias = name !== '' && !software;
  return antialias;
}

/**
 * Whether the page's WebGL is a software rasteriser (no multisampling): views then draw once
 * more at twice the resolution when still, and make their pipelines in pieces before their
 * first draw (pipelineWarmup.ts). Runs the probe of `wantAntialias` if nothing has yet.
 */
export function softwareRendering(): boolean {
  if (antialias === null) wantAntialias();
  return software;
}

const liveCount = (): number =>
  [...entries.values()].filter((e) => e.status === 'live' || e.status === 'restoring').length;

function makeRenderer(entry: Entry): WebGLRenderer {
  const renderer = new WebGLRenderer({
    canvas: entry.canvas,
    antialias: wantAntialias(),
    alpha: true,
  });
  renderer.setPixelRatio(1); // sizes are given in device pixels
  entry.renderer = renderer;
  entry.lose = renderer.getContext().getExtension('WEBGL_lose_context');
  return renderer;
}

function count(delta: number): void {
  counters.contexts += delta;
  counters.ownContexts += delta;
  counters.maxOwnContexts = Math.max(counters.maxOwnContexts, counters.ownContexts);
}

/** Takes the context of the least recently drawn holder off the screen; false if none is. */
function evictOne(): boolean {
  let oldest: [ContextClient, Entry] | null = null;
  for (const pair of entries)
    if (pair[1].status === 'live' && pair[1].lose && !pair[0].visible())
      if (!oldest || pair[1].used < oldest[1].used) oldest = pair;
  if (!oldest) return false;
  takeBack(...oldest);
  return true;
}

/**
 * Takes a live context back from its holder (lost on purpose, so the browser can give it to
 * another canvas, and restored when the holder draws again); the holder draws anew.
 */
function takeBack(client: ContextClient, entry: Entry): void {
  entry.status = 'evicting';
  entry.renderer?.dispose();
  entry.renderer = null;
  entry.lose!.loseContext();
  count(-1);
  client.released();
}

/**
 * The client's own renderer for `canvas` (a canvas that has never had a 2-D context), made, or
 * given back after it was taken; null in the one-context mode, without WebGL, or past the cap
 * with every holder on screen (then draw through the shared renderer).
 */
export function contextFor(client: ContextClient, canvas: HTMLCanvasElement): OwnContext | null {
  const have = entries.get(client);
  if (have?.status === 'live') {
    have.used = ++clock;
    return { renderer: have.renderer!, lost: have.lost };
  }
  if (have?.status === 'restoring') return 'pending';
  if (contextMode() === 'shared' || !available || have?.status === 'evicting') return null;
  if (liveCount() >= MAX_CONTEXTS && !evictOne()) return null;
  if (have) {
    // Given back: the browser restores the context, then a new renderer takes it.
    have.status = 'restoring';
    have.used = ++clock;
    count(1);
    have.lose!.restoreContext();
    return 'pending';
  }
  const entry: Entry = {
    canvas,
    renderer: null,
    lose: null,
    status: 'live',
    lost: false,
    used: ++clock,
  };
  try {
    makeRenderer(entry);
  } catch {
    // three.js throws when the canvas gives no WebGL context (a browser's own cap, WebGL off):
    // no more contexts of the views' own; they draw through the shared renderer.
    available = false;
    return null;
  }
  count(1);
  canvas.addEventListener('webglcontextlost', (e) => {
    e.preventDefault(); // allow restoration
    if (entry.status === 'evicting') entry.status = 'evicted';
    else if (entry.status === 'live') {
      entry.lost = true;
      client.lostChanged(true);
    }
  });
  canvas.addEventListener('webglcontextrestored', () => {
    if (entry.status === 'restoring') {
      try {
        // Lost again before this event came (the browser's own cap on contexts): a renderer
        // made on it would fail, after saying so in the console. It waits, as if taken back.
        if (canvas.getContext('webgl2')?.isContextLost()) throw new RangeError('lost again');
        makeRenderer(entry);
        entry.status = 'live';
      } catch {
        // Lost again, or no context to be had (three.js throws): the view draws shared.
        entry.status = 'evicted';
        count(-1);
      }
      client.lostChanged(false);
    } else if (entry.status === 'live' && entry.lost) {
      entry.lost = false; // three.js sets its own state up again
      client.lostChanged(false);
    }
  });
  entries.set(client, entry);
  return { renderer: entry.renderer!, lost: false };
}

/** Gives the client's context up for good (a view destroyed). */
export function releaseContext(client: ContextClient): void {
  const entry = entries.get(client);
  if (!entry) return;
  entries.delete(client);
  if (entry.status === 'live' || entry.status === 'restoring') count(-1);
  entry.renderer?.dispose();
  if (entry.status === 'live') entry.lose?.loseContext();
}

// The page asked for one context: every view gives its own back and draws through the shared one.
onContextMode((m) => {
  if (m !== 'shared') return;
  for (const [client, entry] of [...entries])
    if (entry.status === 'live' && entry.lose) takeBack(client, entry);
});
