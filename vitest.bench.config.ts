import { defineConfig } from 'vitest/config';

/** `npm run bench`: speed measured in benchmarks, never in timed unit tests. */
export default defineConfig({
  test: {
    benchmark: { include: ['bench/**/*.bench.ts'] },
    environment: 'node',
  },
});
