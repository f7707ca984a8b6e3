// The production page's Content-Security-Policy: its meta tag allows only the page's own scripts
// (no inline script, no eval), nothing the app loads while it draws, changes texture or pattern
// breaks it, and it is enforced: an inline script injected into the page does not run. Violations
// arrive as queued events: a test provokes one last, marked violation and waits for it, so that
// every violation before it has arrived too.

import type { Page } from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { BrowserSession, type AppPage } from './support/browser-session';
import { pollUntil, waitInPage } from './support/waits';

interface Violation {
  readonly directive: string;
  readonly blocked: string;
  readonly sample: string;
}

const CSP_CONSOLE = /Content Security Policy/i;

/** Records every `securitypolicyviolation` event of the page, from before its first script. */
async function recordViolations(page: Page, consoleLines: string[]): Promise<void> {
  page.on('console', (message) => {
    if (CSP_CONSOLE.test(message.text())) consoleLines.push(`${message.type()}: ${message.text()}`);
  });
  await page.evaluateOnNewDocument(() => {
    const violations: { directive: string; blocked: string; sample: string }[] = [];
    (window as unknown as { cspViolations: typeof violations }).cspViolations = violations;
    window.addEventListener(
      'securitypolicyviolation',
      (event) =>
        violations.push({ directive: event.effectiveDirective, blocked: event.blockedURI, sample: event.sample }),
      true,
    );
  });
}

const violations = (page: Page): Promise<Violation[]> =>
  page.evaluate(() => [...(window as unknown as { cspViolations: Violation[] }).cspViolations]);

/** Images from an origin the policy does not allow: each call's marked last violation. */
const SENTINEL_CONSOLE = /sentinel\.invalid/;
let sentinels = 0;

/**
 * Provokes a sentinel violation and waits until both its event and its console line have come;
 * returns the violations and the CSP console lines that came before it.
 */
async function violationsBeforeSentinel(page: Page): Promise<{ events: Violation[]; console: string[] }> {
  const sentinel = `http://sentinel.invalid/${++sentinels}.png`;
  await page.evaluate((url) => {
    new Image().src = url;
  }, sentinel);
  await waitInPage(
    page,
    `the violation event for ${sentinel}`,
    (url: string) => (window as unknown as { cspViolations: Violation[] }).cspViolations.some((v) => v.blocked === url),
    [sentinel],
  );
  await pollUntil(page, `the console line for ${sentinel}`, () =>
    Promise.resolve(cspConsole.some((line) => line.includes(sentinel))),
  );
  const events = await violations(page);
  const lines = cspConsole.splice(0);
  const last = events.findIndex((v) => v.blocked === sentinel);
  return {
    events: events.slice(0, last),
    console: lines.slice(
      0,
      lines.findIndex((l) => l.includes(sentinel)),
    ),
  };
}

/** Directive name → its source list, as the meta tag states them. */
function directives(policy: string): Map<string, string[]> {
  const parsed = new Map<string, string[]>();
  for (const part of policy.split(';')) {
    const [name, ...sources] = part.trim().split(/\s+/);
    if (name && !parsed.has(name.toLowerCase())) parsed.set(name.toLowerCase(), sources);
  }
  return parsed;
}

let session: BrowserSession;
let app: AppPage;
const cspConsole: string[] = [];

beforeAll(async () => {
  session = await BrowserSession.start();
  app = await session.open('size=64x64&animate=0', {
    beforeNavigation: (page) => recordViolations(page, cspConsole),
    expectedConsole: [SENTINEL_CONSOLE],
  });
});
afterAll(async () => session?.close());

describe('content security policy', () => {
  it('is a meta tag ahead of every script that allows only the page’s own scripts', async () => {
    const meta = await app.page.evaluate(() => {
      const tags = [...document.querySelectorAll('meta')].filter(
        (m) => m.httpEquiv.toLowerCase() === 'content-security-policy',
      );
      const first = tags[0];
      const script = document.querySelector('script');
      const beforeScripts =
        !!first && (!script || !!(first.compareDocumentPosition(script) & Node.DOCUMENT_POSITION_FOLLOWING));
      return {
        count: tags.length,
        content: first?.content ?? '',
        inHead: first?.parentElement === document.head,
        beforeScripts,
      };
    });
    expect(meta.count, 'CSP meta tags').toBe(1);
    expect(meta.inHead).toBe(true);
    expect(meta.beforeScripts, 'a policy applies only to what comes after it').toBe(true);
    const policy = directives(meta.content);
    const scriptSources = policy.get('script-src');
    expect(scriptSources, `script-src in "${meta.content}"`).toBeDefined();
    expect(scriptSources).toContain("'self'");
    for (const loophole of [
      "'unsafe-inline'",
      "'unsafe-eval'",
      "'unsafe-hashes'",
      "'wasm-unsafe-eval'",
      '*',
      'data:',
      'blob:',
      'http:',
      'https:',
    ]) {
      expect(scriptSources, `script-src allows ${loophole}`).not.toContain(loophole);
    }
    expect(policy.get('object-src')).toEqual(["'none'"]);
    expect(policy.get('base-uri')).toEqual(["'self'"]);
  });

  it('is never violated while the app draws, toggles the texture and switches pattern', async () => {
    const { page } = app;
    await page.evaluate(async () => {
      const api = window.torusApp;
      await api.frame();
      for (const params of [
        { texture: '0' },
        { texture: '1' },
        { pattern: 'geometric' },
        { pattern: 'waves' },
        { pattern: 'checkered' },
        { view: 'normal' },
        { view: 'shaded', aa: '1' },
      ]) {
        await api.set(params);
        await api.frame();
      }
      await api.pixels();
      await api.debug.peerFrame();
    });
    await page.click('#texture');
    await page.select('#pattern', 'waves');
    await page.evaluate(() => window.torusApp.frame());
    const before = await violationsBeforeSentinel(page);
    expect(before.events).toEqual([]);
    expect(before.console).toEqual([]);
  });

  it('is enforced: an injected inline script, inline handler and eval are all refused', async () => {
    const { page } = app;
    app.expectConsole(CSP_CONSOLE);
    const before = (await violations(page)).length;
    cspConsole.length = 0;
    await page.evaluate(() => {
      const script = document.createElement('script');
      script.textContent = 'window.__inlineRan = 1';
      document.head.append(script);
      const handler = document.createElement('button');
      handler.setAttribute('onclick', 'window.__handlerRan = 1');
      document.body.append(handler);
      handler.click();
      handler.remove();
      // eval() here would run as DevTools code, which the policy exempts; a timer given a string
      // compiles it as the page's own code.
      (setTimeout as (code: string, ms: number) => number)('window.__evalRan = 1', 0);
    });
    await waitInPage(
      page,
      'three violations for the injected code',
      (count: number) => (window as unknown as { cspViolations: Violation[] }).cspViolations.length >= count,
      [before + 3],
    );
    const refused = await violationsBeforeSentinel(page);
    const ran = await page.evaluate(() => {
      const flags = window as unknown as { __inlineRan?: number; __handlerRan?: number; __evalRan?: number };
      return { inline: flags.__inlineRan, handler: flags.__handlerRan, eval: flags.__evalRan };
    });
    expect(ran, 'injected code that ran').toEqual({ inline: undefined, handler: undefined, eval: undefined });
    const injected = refused.events.slice(before);
    expect(injected.map((v) => v.directive).sort()).toEqual(['script-src', 'script-src-attr', 'script-src-elem']);
    expect(injected.map((v) => v.blocked).sort()).toEqual(['eval', 'inline', 'inline']);
    expect(refused.console, 'the console names the policy for each refusal').toHaveLength(3);
  });
});
