/**
 * The element's manifest and the generated references in docs/ (scripts/manifest.ts,
 * scripts/docs.mjs): every attribute the element observes is documented, and docs/ is what the
 * sources generate today (run `npm run docs` after changing a doc comment).
 */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { PANEL_NAMES, STATE_KEYS } from '../../src/state';
import { generatedDocs } from '../../scripts/generatedDocs';
import { buildManifest } from '../../scripts/manifest';

const manifest = buildManifest();
const element = manifest.modules[0]!.declarations[0]!;

describe('the Custom Elements Manifest', () => {
  it('names the element and documents every attribute it observes, with the panels as values', () => {
    expect(element.tagName).toBe('perspective-lab');
    const names = element.attributes.map((a) => a.name).sort();
    expect(names).toEqual(
      ['panel', 'group', 'aspect', 'theme', 'present', 'webgl', 'preset', ...STATE_KEYS].sort(),
    );
    const panel = element.attributes.find((a) => a.name === 'panel')!;
    for (const p of PANEL_NAMES) expect(panel.type!.text).toContain(`'${p}'`);
  });

  it('lists the API: state, derived, setState, whenLoaded; the statechange event; --pl-* properties; parts', () => {
    const members = element.members.map((m) => m.name);
    for (const m of ['state', 'derived', 'setState', 'whenLoaded', 'spotlight', 'applyText'])
      expect(members).toContain(m);
    expect(element.events.map((e) => e.name)).toEqual(['statechange']);
    const props = element.cssProperties.map((p) => p.name);
    for (const p of ['--pl-accent', '--pl-ink', '--pl-paper', '--pl-font'])
      expect(props).toContain(p);
    expect(element.cssParts.map((p) => p.name)).toEqual(
      expect.arrayContaining(['panel', 'controls', 'view', 'readouts', 'status']),
    );
  });

  it('docs/ holds what the sources generate today (else: npm run docs)', async () => {
    for (const [path, text] of Object.entries(await generatedDocs()))
      expect(readFileSync(path, 'utf8'), path).toBe(text);
  }, 60_000);
});
