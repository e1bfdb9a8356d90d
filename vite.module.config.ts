import { defineConfig } from 'vite';
import embed from './vite.embed.config.ts';

/**
 * dist/module/perspective-lab.js (`perspective-lab/module`): the same element and chunks as
 * dist/perspective-lab.js, except that three.js, KaTeX's code and the d3 modules are imported
 * by name, as peer dependencies, for a host whose bundler already has them: one copy of each on
 * its page. KaTeX's stylesheet and fonts (renamed: katexStyles.ts) stay the element's own.
 */
const LIBRARIES = /^(three(\/.*)?|katex|d3-[a-z]+)$/;

export default defineConfig({
  ...embed,
  build: {
    ...embed.build,
    outDir: 'dist/module',
    rolldownOptions: {
      ...embed.build!.rolldownOptions,
      external: (id: string) => LIBRARIES.test(id),
    },
  },
});
