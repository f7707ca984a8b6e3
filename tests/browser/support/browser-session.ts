// The browser tests' session: the app in headless Chromium (tools/browser/app-browser.ts), with
// each file's work held to its budget (the largest canvas it opened, its waits), and the helpers
// the tests share. Under vitest a session joins the run's one Chromium (tests/support/shared-browser.ts)
// in a browser context of its own; one that needs other launch flags gets a browser of its own.
// After every test, each page a session opened is checked for page errors and console errors the
// test did not expect (tests/browser/support/after-each.ts).

import type { Page } from 'puppeteer-core';
import { inject } from 'vitest';
import { AppBrowser, type AppPage, type OpenOptions } from '../../../tools/browser/app-browser';
import { checkCanvasBudget, recordCanvas } from './canvas-budget';
import { reportWaits } from './waits';

export type { AppPage, OpenOptions } from '../../../tools/browser/app-browser';

/** What torusApp.state() reports on `page`. */
export const appState = (page: Page) => page.evaluate(() => window.torusApp.state());

/**
 * Resolves two animation frames later, when input the page was sent has reached the app's state:
 * Chromium dispatches queued input at the start of a frame, and the controls turn it into one state
 * change in that frame's animation callbacks. Frames, not a time: it holds on any machine.
 */
export const afterTwoFrames = (page: Page) =>
  page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));

/** Every page this file opened, with how many of its problems were already reported. */
const watched: { app: AppPage; reported: number }[] = [];

/** Page and console errors not expected, on any page this file opened, since the last call. */
export function takeProblems(): string[] {
  const found: string[] = [];
  for (const entry of watched) {
    found.push(...entry.app.problems.slice(entry.reported));
    entry.reported = entry.app.problems.length;
  }
  return found;
}

export class BrowserSession extends AppBrowser {
  /**
   * The run's shared Chromium in a fresh context; with `webgpu: false` (a flag the shared one
   * cannot change) or outside a vitest run, a browser and a server of its own.
   */
  static override async start(options: { webgpu?: boolean } = {}): Promise<BrowserSession> {
    const endpoint = process.env.VITEST ? inject('sharedChromium') : undefined;
    const server = process.env.VITEST ? inject('sharedServer') : undefined;
    if (options.webgpu !== false && endpoint && server) {
      return new BrowserSession(await AppBrowser.join(endpoint, server));
    }
    return new BrowserSession(await AppBrowser.launch(options));
  }

  /** Test pages build nothing ahead unless a test asks (idle-time building would load the suite's machine). */
  override async open(query = '', options: OpenOptions = {}): Promise<AppPage> {
    const app = await super.open(query, { buildAhead: false, ...options });
    watched.push({ app, reported: 0 });
    return app;
  }

  override async close(): Promise<void> {
    await reportWaits();
    await super.close();
    await checkCanvasBudget();
  }

  protected override opened(width: number, height: number): void {
    recordCanvas(width, height);
  }
}
