/**
 * `npm run lighthouse`: issue 24's second opinion on the reader's page — Lighthouse 12.2's
 * performance score, with its first and largest contentful paints, blocked time and layout shift,
 * for the demo and the lab, on its mobile (simulated 4× slower CPU, slow 4G) and desktop
 * settings. Run on the built app (`npm run build` first), in Debian's Chromium. Lighthouse is not
 * a dependency of the project: `npx` fetches it from the npm registry the first time.
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { CHROMIUM, FLAGS } from './chromium';
import { startPreview } from './preview';

const PAGES = ['embed-demo.html', 'index.html'] as const;
const SETTINGS = ['mobile', 'desktop'] as const;

interface Report {
  readonly lighthouseVersion: string;
  readonly categories: { readonly performance: { readonly score: number | null } };
  readonly audits: Record<string, { readonly displayValue?: string }>;
}

export async function main(): Promise<void> {
  const { base, stop } = await startPreview();
  const dir = mkdtempSync(join(tmpdir(), 'lighthouse-'));
  const rows: string[] = [];
  let version = '';
  try {
    for (const page of PAGES)
      for (const setting of SETTINGS) {
        const out = join(dir, `${page}-${setting}.json`);
        execFileSync(
          'npx',
          [
            '--yes',
            'lighthouse@12.2',
            `${base}${page}`,
            ...(setting === 'desktop' ? ['--preset=desktop'] : []),
            '--only-categories=performance',
            '--output=json',
            `--output-path=${out}`,
            '--quiet',
            `--chrome-flags=${FLAGS.join(' ')}`,
          ],
          { stdio: 'inherit', env: { ...process.env, CHROME_PATH: CHROMIUM } },
        );
        const report = JSON.parse(readFileSync(out, 'utf8')) as Report;
        version = report.lighthouseVersion;
        const shown = (id: string): string => report.audits[id]?.displayValue ?? '—';
        const score = report.categories.performance.score;
        rows.push(
          `| ${page} | ${setting} | ${score === null ? '—' : Math.round(score * 100)} | ${shown('first-contentful-paint')} | ${shown('largest-contentful-paint')} | ${shown('total-blocking-time')} | ${shown('cumulative-layout-shift')} |`,
        );
      }
  } finally {
    stop();
    rmSync(dir, { recursive: true, force: true });
  }
  console.log(`\nLighthouse ${version}, performance:\n`);
  console.log('| page | settings | score | FCP | LCP | TBT | CLS |');
  console.log('| --- | --- | --- | --- | --- | --- | --- |');
  for (const row of rows) console.log(row);
}
