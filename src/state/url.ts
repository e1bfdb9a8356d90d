/**
 * The state in a URL query string (embed-api.md): a copied link reproduces the view.
 */
import type { LabState, StateKey } from './keys';
import { DEFAULT_STATE, STATE_KEYS, formatValue, isStateKey } from './keys';

/** The panels, `lab` first, then in the order the lab shows them: §3, then §2 and §2 turned round, then §4. */
export const PANEL_NAMES = [
  'lab',
  'rotation',
  'gimbal',
  'compose',
  'q8',
  'scene',
  'picture',
  'camera',
  'airy',
  'projective',
] as const;
export type PanelName = (typeof PANEL_NAMES)[number];

/** The keys a link needs: the mode's own, order and frame, and whatever is not the default. */
export function keysToWrite(state: LabState): StateKey[] {
  const own: Record<LabState['mode'], StateKey[]> = {
    euler: ['angles'],
    axis: ['axis', 'angle'],
    quat: ['quat'],
  };
  const derivedRotation: StateKey[] = ['angles', 'axis', 'angle', 'quat'];
  return STATE_KEYS.filter((k) => {
    if (k === 'mode' || k === 'order' || k === 'frame') return true;
    if (derivedRotation.includes(k)) return own[state.mode].includes(k);
    return formatValue(state[k]) !== formatValue(DEFAULT_STATE[k]);
  });
}

/** The query string (without "?") for a state and the panel shown. */
export function queryFromState(state: LabState, panel: string): string {
  const params = new URLSearchParams();
  if (panel !== 'lab') params.set('panel', panel);
  for (const key of keysToWrite(state)) params.set(key, formatValue(state[key]));
  // Commas, colons and semicolons are safe in a query; keep links readable.
  return params.toString().replace(/%2C/g, ',').replace(/%3A/g, ':').replace(/%3B/g, ';');
}

/**
 * Splits a query string into the panel name, the raw text of the state keys and preset, the
 * keys that are none of these, and those given more than once (the last of each is used, and
 * `repeated` says which, as `key=value`). `parent` (URL only) names the origin of the page that
 * frames index.html, the only one it posts its state and height to (default: any, `*`).
 */
export function readQuery(search: string): {
  panel: string;
  input: Record<string, string>;
  unknown: string[];
  repeated: string[];
  parent: string | null;
} {
  const params = new URLSearchParams(search);
  const input: Record<string, string> = {};
  const unknown: string[] = [];
  const seen = new Map<string, number>();
  let panel = 'lab';
  let parent: string | null = null;
  for (const [key, value] of params) {
    seen.set(key, (seen.get(key) ?? 0) + 1);
    if (key === 'panel') panel = value;
    else if (key === 'parent') parent = value;
    else if (key === 'preset' || isStateKey(key)) input[key] = value;
    else unknown.push(key);
  }
  const repeated = [...seen]
    .filter(([key, n]) => n > 1 && key !== 'panel' && (key === 'preset' || isStateKey(key)))
    .map(([key]) => `${key}=${input[key]!.slice(0, 32)}`);
  return { panel, input, unknown: [...new Set(unknown)], repeated, parent };
}

/** An origin as `postMessage` takes it (`https://host[:port]`), or null if `text` is none. */
export function originOf(text: string): string | null {
  try {
    const origin = new URL(text).origin;
    return origin !== 'null' && origin === text.replace(/\/$/, '') ? origin : null;
  } catch {
    return null;
  }
}
