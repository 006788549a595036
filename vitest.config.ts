import { defineConfig } from 'vitest/config';
import { packageEntries } from './vite.config.js';

// Two groups: the unit/package tests run in parallel first; then the browser tests (tests/e2e) run one file at a
// time, because each drives a software-rendered Chromium and two of them at once on a 2-core machine starve each
// other's animation clocks.
export default defineConfig({
  // Page modules loaded by unit tests (tests/examples) import the package by name, as on the site.
  resolve: { alias: packageEntries },
  test: {
    testTimeout: 60_000,
    hookTimeout: 300_000,
    benchmark: { include: ['bench/**/*.bench.ts'] },
    projects: [
      {
        extends: true,
        test: {
          name: 'unit',
          include: ['tests/**/*.test.ts'],
          exclude: ['tests/e2e/**', '**/node_modules/**'],
          sequence: { groupOrder: 0 },
        },
      },
      {
        extends: true,
        test: {
          name: 'e2e',
          include: ['tests/e2e/**/*.test.ts'],
          // Builds the example site once when the browser tests are selected.
          globalSetup: ['tests/e2e/globalSetup.ts'],
          fileParallelism: false,
          maxWorkers: 1,
          sequence: { groupOrder: 1 },
        },
      },
    ],
  },
});
