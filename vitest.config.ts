import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    projects: [
      {
        test: {
          name: 'unit',
          include: [
            'tests/core/**/*.test.ts',
            'tests/state/**/*.test.ts',
            'tests/scripts/**/*.test.ts',
            'tests/panels/**/*.test.ts',
            'tests/render/**/*.test.ts',
          ],
          environment: 'node',
        },
      },
      {
        // The framework projects installed from the registry: mostly waiting on the network, so
        // they run beside the browser tests rather than after them. They need the built dist/
        // (the e2e project's global setup builds it first) but not its server.
        test: {
          name: 'registry',
          include: ['tests/e2e/frameworks.test.ts'],
          environment: 'node',
          testTimeout: 120_000,
          hookTimeout: 300_000,
        },
      },
      {
        test: {
          name: 'e2e',
          include: ['tests/e2e/**/*.test.ts'],
          exclude: ['tests/e2e/frameworks.test.ts'],
          environment: 'node',
          globalSetup: ['tests/e2e/global-setup.ts'],
          testTimeout: 60_000,
          hookTimeout: 180_000,
          // One Chromium at a time on a 2-core machine.
          fileParallelism: false,
        },
      },
    ],
  },
});
