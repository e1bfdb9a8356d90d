/**
 * The element's fonts in other people's pages (issue 27): KaTeX's families renamed in rules and
 * faces alike, the font files' names untouched, and the faces moved to the asset path.
 */
import { describe, expect, it } from 'vitest';
import { getAssetPath, setAssetPath, withAssetPath } from '../../src/render/assetPath';
import { readFileSync } from 'node:fs';
import { FONT_PREFIX, renameFontFamilies } from '../../src/render/katexStyles';

describe('renameFontFamilies', () => {
  it('renames KaTeX families in font and font-family values, never in file names', () => {
    const face =
      '@font-face{font-family:KaTeX_Main;src:url(fonts/KaTeX_Main-Regular.woff2) format("woff2")}';
    expect(renameFontFamilies(face)).toBe(
      '@font-face{font-family:PerspectiveLab-KaTeX_Main;src:url(fonts/KaTeX_Main-Regular.woff2) format("woff2")}',
    );
    expect(renameFontFamilies('.katex{font:normal 1.21em KaTeX_Main,Times New Roman,serif}')).toBe(
      '.katex{font:normal 1.21em PerspectiveLab-KaTeX_Main,Times New Roman,serif}',
    );
    expect(renameFontFamilies(".x{font-family:'KaTeX_Size1'}")).toBe(
      ".x{font-family:'PerspectiveLab-KaTeX_Size1'}",
    );
  });

  it('leaves no family of KaTeX’s own name in KaTeX’s whole stylesheet, and every file name', () => {
    const css = readFileSync('node_modules/katex/dist/katex.min.css', 'utf8');
    const renamed = renameFontFamilies(css);
    expect(renamed).toContain(`${FONT_PREFIX}KaTeX_Main`);
    expect(/font(-family)?:[^;}]*(?<![-\w])KaTeX_/.test(renamed)).toBe(false);
    const files = (text: string) => text.match(/KaTeX_[\w-]+\.woff2/g) ?? [];
    expect(files(renamed)).toEqual(files(css));
    expect(files(css).length).toBe(20);
  });
});

describe('setAssetPath', () => {
  it('moves every font file to the folder named, keeping its name', () => {
    const css = '@font-face{src:url("https://cdn.example/x/KaTeX_Main-Regular-a1b2.woff2?v=1")}';
    expect(withAssetPath(css, '/static/pl/')).toBe(
      '@font-face{src:url("/static/pl/KaTeX_Main-Regular-a1b2.woff2")}',
    );
    expect(withAssetPath(css, null)).toBe(css);
    expect(withAssetPath('a{b:url(data:font/woff2;base64,AAAA)}', '/p/')).toBe(
      'a{b:url(data:font/woff2;base64,AAAA)}',
    );
  });

  it('adds the trailing slash, and refuses what is not a folder', () => {
    setAssetPath('/assets/pl');
    expect(getAssetPath()).toBe('/assets/pl/');
    setAssetPath(new URL('https://cdn.example/pl/'));
    expect(getAssetPath()).toBe('https://cdn.example/pl/');
    expect(() => setAssetPath('  ')).toThrow(TypeError);
    expect(() => setAssetPath(42 as unknown as string)).toThrow(TypeError);
    expect(getAssetPath()).toBe('https://cdn.example/pl/');
  });
});
