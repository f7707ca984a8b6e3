import { defineConfig } from 'vitest/config';
import BudgetSequencer from './tests/support/budget-sequencer';

// Two projects: fast unit tests of the maths and host logic, and browser tests that drive the
// production build in headless Chromium, two files at a time: a browser test spends much of its
// time waiting on the page or the GPU process, which the other file's drawing fills. The browser
// files share one Chromium (tests/support/shared-browser.ts). After a run, each browser file's time is printed against its budget in docs/testing.md.
export default defineConfig({
  test: {
    reporters: ['default', './tests/support/budget-reporter.ts'],
    // The browser files start longest first (their budgets in docs/testing.md).
    sequence: { sequencer: BudgetSequencer },
    projects: [
      {
        test: {
          name: 'unit',
          include: ['tests/unit/**/*.test.ts'],
          environment: 'node',
          // The unit tests first, then the browser tests (with their own number of workers).
          sequence: { groupOrder: 0 },
        },
      },
      {
        test: {
          name: 'browser',
          include: ['tests/browser/**/*.test.ts'],
          environment: 'node',
          maxWorkers: 2,
          // One Chromium and one server for the run; each file works in a browser context of its own.
          globalSetup: ['./tests/support/shared-browser.ts'],
          setupFiles: ['./tests/browser/support/after-each.ts'],
          sequence: { groupOrder: 1 },
          testTimeout: 300_000,
          hookTimeout: 300_000,
        },
      },
    ],
  },
});
