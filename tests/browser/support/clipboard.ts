// The clipboard stubbed before a page's scripts run, so that what the page copies can be read back
// (headless Chromium refuses writes without a user's permission), and axe allowed in past the
// page's security policy: what the tests of Copy buttons need before navigation.

import type { Page } from 'puppeteer-core';
import type { AppPage, BrowserSession, OpenOptions } from './browser-session';

/** Stubs `navigator.clipboard.writeText` on `page` and lets axe's script in. */
export async function stubClipboard(page: Page): Promise<void> {
  await page.setBypassCSP(true);
  await page.evaluateOnNewDocument(() => {
    const copied: string[] = [];
    Object.defineProperty(window, 'copiedTexts', { value: copied });
    Object.defineProperty(navigator, 'clipboard', {
      configurable: true,
      value: { writeText: (text: string) => Promise.resolve(void copied.push(text)) },
    });
  });
}

/** The texts the page has copied so far, oldest first. */
export const copiedTexts = (page: Page): Promise<string[]> =>
  page.evaluate(() => (window as unknown as { copiedTexts: string[] }).copiedTexts.slice());

/** Opens the app in a page of `session` with the clipboard stubbed (after any `beforeNavigation` of its own). */
export function openWithClipboard(session: BrowserSession, query: string, options: OpenOptions = {}): Promise<AppPage> {
  const before = options.beforeNavigation;
  return session.open(query, {
    ...options,
    beforeNavigation: async (page) => {
      await before?.(page);
      await stubClipboard(page);
    },
  });
}
