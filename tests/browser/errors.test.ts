// What the app does with what it cannot use: no WebGPU, a texture that fails to load, a bad URL
// value, a WGSL error. It says so clearly and, where it can, goes on with what it had.

import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { BrowserSession } from './support/browser-session';
import { saveScreenshot } from './support/golden';
import { assertNotBlank, pixelAt, readCanvas } from './support/images';

describe('without WebGPU', () => {
  let session: BrowserSession;
  beforeAll(async () => {
    session = await BrowserSession.start({ webgpu: false });
  });
  afterAll(async () => session?.close());

  it('shows what is missing in the page, rejects ready, and throws nothing uncaught', async () => {
    const app = await session.open('size=64x64', { waitReady: false });
    const outcome = await app.page.evaluate(() =>
      window.torusApp.ready.then(
        () => 'resolved',
        (error: Error) => `rejected: ${error.message}`,
      ),
    );
    expect(outcome).toMatch(/^rejected: .*WebGPU/);
    const panel = await app.page.$eval('#fatal', (el) => ({
      hidden: (el as HTMLElement).hidden,
      text: el.textContent ?? '',
    }));
    expect(panel.hidden).toBe(false);
    expect(panel.text).toMatch(/WebGPU/);
    expect(panel.text).toMatch(/Chrome|Edge|Safari|Firefox/);
    expect(await app.page.$eval('#view', (c) => (c as HTMLCanvasElement).hidden)).toBe(true);
    expect(await app.page.$eval('#loading', (el) => (el as HTMLElement).hidden)).toBe(true);
  });
});

describe('with WebGPU', () => {
  let session: BrowserSession;
  beforeAll(async () => {
    session = await BrowserSession.start();
  });
  afterAll(async () => session?.close());

  it('shows a notice and a placeholder when a texture fails to load, and keeps running', async () => {
    const app = await session.open('size=128x128&animate=0', {
      expectedConsole: [/Failed to load resource: net::ERR_FAILED .*checkered/],
      beforeNavigation: async (page) => {
        await page.setRequestInterception(true);
        page.on('request', (request) => {
          void (/checkered[^/]*\.png/.test(request.url()) ? request.abort() : request.continue());
        });
      },
    });
    const notice = await app.page.$eval('#notices', (el) => el.textContent ?? '');
    expect(notice).toMatch(/checkered pattern could not be loaded/);
    const image = await readCanvas(app.page);
    saveScreenshot('texture-fallback', image);
    assertNotBlank(image);
    let magenta = 0;
    for (let y = 0; y < image.height; y++) {
      for (let x = 0; x < image.width; x++) {
        const [r, g, b] = pixelAt(image, x, y);
        if (r > 100 && b > 90 && g < 40) magenta++;
      }
    }
    expect(magenta).toBeGreaterThan(200);
    await app.page.evaluate(() => window.torusApp.set({ pattern: 'waves' }));
    expect((await app.page.evaluate(() => window.torusApp.state())).pattern).toBe('waves');
    await app.page.close();
  });

  it('ignores a bad URL value with a console warning and uses the default', async () => {
    const warnings: string[] = [];
    const app = await session.open('size=64x64&animate=0&fov=wide&R=-2&view=xray', {
      beforeNavigation: (page) => {
        page.on('console', (m) => m.type() === 'warn' && warnings.push(m.text()));
        return Promise.resolve();
      },
    });
    const state = await app.page.evaluate(() => window.torusApp.state());
    expect(state).toMatchObject({ fov: '45', R: '1', view: 'shaded' });
    expect(warnings.join('\n')).toMatch(/fov="wide"/);
    expect(warnings.join('\n')).toMatch(/R="-2"/);
    expect(warnings.join('\n')).toMatch(/view="xray"/);
    await app.page.close();
  });

  it('reports WGSL errors with the shader file and line', async () => {
    const app = await session.open('size=64x64&animate=0');
    const read = (name: string) => ({
      file: `shaders/${name}`,
      code: readFileSync(resolve(import.meta.dirname, '../../shaders', name), 'utf8'),
    });
    const broken = read('shading.wgsl');
    const lines = broken.code.split('\n');
    const line = lines.findIndex((l) => l.includes('fn shadeDiffuse'));
    lines.splice(line + 1, 0, '  let oops = undefinedThing * 2.0;');
    const parts = [read('bindings.wgsl'), read('fullscreen.wgsl'), { file: broken.file, code: lines.join('\n') }];
    const errors = await app.page.evaluate((p) => window.torusApp.debug.shaderErrors(p), parts);
    expect(errors.length).toBeGreaterThan(0);
    expect(errors[0]).toMatch(new RegExp(`^shaders/shading\\.wgsl:${line + 2}:\\d+: error: .*undefinedThing`));
    const clean = await app.page.evaluate((p) => window.torusApp.debug.shaderErrors(p), parts.slice(0, 2));
    expect(clean).toEqual([]);
    await app.page.close();
  });

  it('sizes the drawing buffer exactly from size=WxH, with CSS pixels at W/dpr', async () => {
    const app = await session.open('size=300x200&animate=0', { deviceScaleFactor: 2 });
    const box = await app.page.$eval('#view', (c) => {
      const canvas = c as HTMLCanvasElement;
      const rect = canvas.getBoundingClientRect();
      return { width: canvas.width, height: canvas.height, cssWidth: rect.width, cssHeight: rect.height };
    });
    expect(box).toEqual({ width: 300, height: 200, cssWidth: 150, cssHeight: 100 });
    const image = await readCanvas(app.page);
    expect([image.width, image.height]).toEqual([300, 200]);
    await app.page.close();
  });
});
