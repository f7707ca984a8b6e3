// The browser tests' session: the app in headless Chromium (tools/browser/app-browser.ts), with
// each file's work held to its budget (the largest canvas it opened, its waits), and the helpers
// the tests share. A test fails on any page error or console error it did not expect.

import type { Page } from 'puppeteer-core';
import { AppBrowser } from '../../../tools/browser/app-browser';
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

export class BrowserSession extends AppBrowser {
  static override async start(options: { webgpu?: boolean } = {}): Promise<BrowserSession> {
    const [server, browser] = await AppBrowser.launch(options);
    return new BrowserSession(browser, server);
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
