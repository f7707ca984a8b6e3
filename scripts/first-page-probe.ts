// npx tsx scripts/first-page-probe.ts [launches]: does the app's first page in a freshly launched
// headless Chromium get a GPU? Each launch opens the app page first (no warm-up page), records
// every requestAdapter() answer and how the start ended, then closes the browser. Prints one line
// per launch and a summary; docs/results/2026-12-15-reliability.md holds the figures it gave.

import { launchChromium } from '../tools/browser/chromium';
import { startStaticServer } from '../tools/browser/static-server';

const launches = Number(process.argv[2] ?? 12);

interface Outcome {
  readonly answers: string[];
  readonly ready: string;
  readonly milliseconds: number;
  /** Distinct colours of the first picture read back (1 would be a blank canvas). */
  readonly colours: number;
  readonly errors: string[];
  /** Warnings about the GPU: a retried adapter, a lost device. */
  readonly warnings: string[];
}

async function probe(url: string): Promise<Outcome> {
  const browser = await launchChromium();
  try {
    const page = await browser.newPage();
    const errors: string[] = [];
    const warnings: string[] = [];
    page.on('console', (message) => {
      if (message.type() === 'error') errors.push(message.text());
      if (message.type() === 'warn' && /GPU|adapter|device/i.test(message.text())) warnings.push(message.text());
    });
    page.on('pageerror', (error) => errors.push(String(error)));
    await page.evaluateOnNewDocument(() => {
      const answers: string[] = [];
      (window as unknown as { adapterAnswers: string[] }).adapterAnswers = answers;
      // eslint-disable-next-line @typescript-eslint/unbound-method -- the wrapper calls it with its own `this`
      const requestAdapter = GPU.prototype.requestAdapter;
      GPU.prototype.requestAdapter = async function (this: GPU, options?: GPURequestAdapterOptions) {
        try {
          const adapter = await requestAdapter.call(this, options);
          answers.push(adapter ? 'adapter' : 'null');
          return adapter;
        } catch (error) {
          answers.push(`threw ${String(error)}`);
          throw error;
        }
      };
    });
    const started = Date.now();
    await page.goto(url, { waitUntil: 'load' });
    const ready = await page.evaluate(() =>
      window.torusApp.ready.then(
        () => 'ready',
        (error: Error) => `rejected: ${error.message}`,
      ),
    );
    const milliseconds = Date.now() - started;
    const colours =
      ready === 'ready'
        ? await page.evaluate(async () => {
            const { data } = await window.torusApp.pixels();
            const seen = new Set<number>();
            for (let i = 0; i < data.length; i += 4) seen.add((data[i]! << 16) | (data[i + 1]! << 8) | data[i + 2]!);
            return seen.size;
          })
        : 0;
    const answers = await page.evaluate(() => (window as unknown as { adapterAnswers: string[] }).adapterAnswers);
    return { answers, ready, milliseconds, colours, errors, warnings };
  } finally {
    await browser.close();
  }
}

const server = await startStaticServer();
const outcomes: Outcome[] = [];
for (let k = 1; k <= launches; k++) {
  const outcome = await probe(`${server.url}?size=64x64&animate=0`);
  outcomes.push(outcome);
  console.log(
    `launch ${k}: ${outcome.ready} in ${outcome.milliseconds} ms, ${outcome.colours} colours; ` +
      `requestAdapter: ${outcome.answers.join(', ')}` +
      (outcome.warnings.length ? `; warnings: ${outcome.warnings.join(' | ')}` : '') +
      (outcome.errors.length ? `; console errors: ${outcome.errors.join(' | ')}` : ''),
  );
}
await server.close();
const firstFailed = outcomes.filter((o) => o.answers[0] !== 'adapter').length;
const started = outcomes.filter((o) => o.ready === 'ready' && o.colours > 1 && o.errors.length === 0).length;
console.log(
  `${launches} fresh launches: the first requestAdapter() failed in ${firstFailed}; ` +
    `the app started cleanly in ${started}`,
);
process.exit(started === launches ? 0 : 1);
