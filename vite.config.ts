import { defineConfig } from 'vite';
import { katexWoff2Only } from './vite.shared.ts';

export default defineConfig({
  base: './',
  plugins: [katexWoff2Only()],
  build: {
    target: 'es2022',
    sourcemap: true,
  },
});
