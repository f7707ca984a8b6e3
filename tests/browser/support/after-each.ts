// Set up before every browser test file: after each test, no page the test's sessions opened may
// have logged a page error or a console error the test did not expect (a test that provokes one
// on purpose lists the lines it expects: OpenOptions.expectedConsole, AppPage.expectConsole).

import { afterEach, expect } from 'vitest';
import { takeProblems } from './browser-session';

afterEach(() => {
  expect(takeProblems(), 'page errors and console errors the test did not expect').toEqual([]);
});
