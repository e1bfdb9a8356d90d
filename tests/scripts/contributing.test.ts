/**
 * CONTRIBUTING.md stays true: every file it names exists, every `npm run` script it names is in
 * package.json, and in each numbered step of "Add a state key" and "Add a panel" every symbol it
 * names is found in one of the files that step names.
 */
import { existsSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';

const guide = readFileSync('CONTRIBUTING.md', 'utf8');
const scripts = Object.keys(
  (JSON.parse(readFileSync('package.json', 'utf8')) as { scripts: Record<string, string> }).scripts,
);
/** Backticked spans of a text. */
const spans = (text: string): string[] => [...text.matchAll(/`([^`]+)`/g)].map((m) => m[1]!);
const isPath = (s: string): boolean => /^[\w.-]+(\/[\w.-]+)+$|^[\w-]+\.(md|json|ts)$/.test(s);
/** Folders the project makes as it runs (.gitignore's lines): named in the guide, absent from a clean checkout. */
const made = readFileSync('.gitignore', 'utf8')
  .split('\n')
  .map((l) => l.trim())
  .filter((l) => /^[\w.-]+$/.test(l));
const isMade = (p: string): boolean => made.some((m) => p === m || p.startsWith(`${m}/`));

describe('CONTRIBUTING.md', () => {
  it('names files that exist and scripts that package.json has', () => {
    const paths = spans(guide)
      .flatMap((s) => s.split(/\s+/))
      .filter((p) => isPath(p) && !isMade(p));
    expect(paths.length).toBeGreaterThan(15);
    for (const p of paths) expect(existsSync(p), p).toBe(true);
    const runs = [...guide.matchAll(/npm run ([\w:-]+)/g)].map((m) => m[1]!);
    expect(runs.length).toBeGreaterThan(3);
    for (const r of runs) expect(scripts, r).toContain(r);
  });

  it('names, in each step of its recipes, symbols found in the files that step names', () => {
    for (const recipe of ['## Add a state key', '## Add a panel']) {
      const start = guide.indexOf(recipe);
      expect(start, recipe).toBeGreaterThanOrEqual(0);
      const body = guide.slice(start, guide.indexOf('\n## ', start + 1));
      const steps = body.split(/\n(?=\d+\. )/).filter((s) => /^\d+\. /.test(s));
      expect(steps.length, recipe).toBeGreaterThanOrEqual(5);
      for (const step of steps) {
        const found = spans(step);
        const files = found.filter((s) => isPath(s) && s.endsWith('.ts'));
        const symbols = found.filter((s) => /^@?[A-Za-z_][\w]*$/.test(s) && !isPath(s));
        if (!files.length) continue;
        const text = files.map((f) => readFileSync(f, 'utf8')).join('\n');
        for (const sym of symbols)
          expect(text.includes(sym), `${recipe}, step "${step.slice(0, 40)}…": ${sym}`).toBe(true);
      }
    }
  });
});
