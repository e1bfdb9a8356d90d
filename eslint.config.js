// @ts-check
import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';

/**
 * The layers, inner to outer. A file may import only from its own layer and the layers
 * before it: src/core <- src/state <- src/render <- src/panels <- src/embed <- src/app.
 * (The app page, index.html, is itself a page of <perspective-lab> elements.)
 */
const layers = ['core', 'state', 'render', 'panels', 'embed', 'app'];

/** @param {string} layer */
function forbiddenFor(layer) {
  return layers.slice(layers.indexOf(layer) + 1).flatMap((l) => [`**/${l}`, `**/${l}/**`]);
}

/** Browser and DOM globals the pure math core must never touch. */
const domGlobals = Object.keys(globals.browser).filter((name) => !(name in globals.es2021));

const layerRules = layers.map((layer) => {
  /** @type {{ group: string[], message: string }[]} */
  const patterns = [];
  if (forbiddenFor(layer).length)
    patterns.push({
      group: forbiddenFor(layer),
      message: `src/${layer} may import only from its own layer and the layers inside it (core <- state <- render <- panels <- embed <- app).`,
    });
  if (layer !== 'render' && layer !== 'panels' && layer !== 'embed' && layer !== 'app') {
    patterns.push({
      group: ['three', 'three/*', 'katex', 'katex/*', 'd3-*'],
      message: `src/${layer} is pure logic: three.js, KaTeX and d3 belong in src/render and outwards.`,
    });
  }
  if (!patterns.length) return { files: [`src/${layer}/**/*.ts`] };
  return {
    files: [`src/${layer}/**/*.ts`],
    rules: { 'no-restricted-imports': ['error', { patterns }] },
  };
});

export default tseslint.config(
  { ignores: ['dist/**', 'node_modules/**', 'test-results/**'] },
  js.configs.recommended,
  ...tseslint.configs.strict,
  {
    languageOptions: {
      ecmaVersion: 2022,
      sourceType: 'module',
      globals: { ...globals.browser, ...globals.node },
    },
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_' }],
      '@typescript-eslint/consistent-type-imports': 'error',
      eqeqeq: ['error', 'always'],
      // With noUncheckedIndexedAccess, `x[i]!` is how in-range indexing is stated.
      '@typescript-eslint/no-non-null-assertion': 'off',
      'no-console': ['error', { allow: ['warn', 'error'] }],
    },
  },
  ...layerRules,
  {
    files: ['src/core/**/*.ts'],
    languageOptions: { globals: { ...globals.es2021 } },
    rules: {
      'no-restricted-globals': [
        'error',
        ...domGlobals.map((name) => ({ name, message: 'src/core has no DOM.' })),
      ],
      'no-restricted-properties': [
        'error',
        { object: 'Math', property: 'random', message: 'src/core is deterministic.' },
      ],
    },
  },
  {
    files: ['scripts/**', 'tests/**', 'bench/**', '*.config.*'],
    rules: { 'no-console': 'off' },
  },
);
