// npm run bench [-- --quick]: frame cost of the ray tracer in headless Chromium (WebGPU on
// SwiftShader) against the production build. Per scene and size, GPU time per frame from
// timestamp queries (wall time where the adapter has none), median of repeated frames after
// warm-up, measured interleaved with a constant-colour full-screen pass (the floor) and the
// classic closed-form solver (the baseline). Then the solver alone in a compute pass, the time
// from navigation to the first frame, and the gzipped size of the production JS. Prints tables
// and writes tests/output/bench.json.

import { mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { BrowserSession } from '../tests/browser/support/browser-session';
import { DIST } from '../tests/browser/support/static-server';

const quick = process.argv.includes('--quick');
const ROUNDS = quick ? 5 : 21;
const WARM_UP = quick ? 2 : 5;
const SIZES = quick ? [512] : [512, 1024];
const SOLVER_RAYS: readonly [number, number] = quick ? [1024, 1024] : [2048, 2048];

/** The app's own first view (frozen at time 0), and three views that stress it differently. */
const SCENES: { name: string; what: string; query: string }[] = [
  { name: 'default', what: "the app's first view", query: '' },
  { name: 'close-up', what: 'the torus fills the screen', query: 'eye=0.3,0.55,1.2&target=0.3,0.2,0' },
  { name: 'far', what: '2000 radii away, narrow fov', query: 'eye=0,1000,1732&fov=0.08' },
  { name: 'small', what: 'the torus covers a small part', query: 'eye=0,9,16' },
];

const median = (values: number[]): number => {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)] ?? Number.NaN;
};

interface FrameRow {
  size: number;
  scene: string;
  floorMs: number;
  oursMs: number;
  classicMs: number;
  oursOverFloor: number;
  oursOverClassic: number;
}

async function measureFrames(session: BrowserSession, size: number, scene: (typeof SCENES)[number]): Promise<FrameRow> {
  const app = await session.open(`size=${size}x${size}&animate=0&stats=0${scene.query ? `&${scene.query}` : ''}`);
  const times = await app.page.evaluate(
    async (rounds, warmUp) => {
      // No named helpers in here: the script runner would wrap them in a helper the page lacks.
      const t = window.torusApp;
      const floor: number[] = [];
      const ours: number[] = [];
      const classic: number[] = [];
      for (let k = 0; k < warmUp + rounds; k++) {
        const f = await t.debug.floorFrame();
        await t.set({ solver: 'robust' });
        const o = await t.frame();
        await t.set({ solver: 'classic' });
        const c = await t.frame();
        if (k >= warmUp) {
          floor.push(f);
          ours.push(o);
          classic.push(c);
        }
      }
      return { floor, ours, classic };
    },
    ROUNDS,
    WARM_UP,
  );
  if (app.problems.length > 0) throw new Error(app.problems.join('\n'));
  await app.page.close();
  const floorMs = median(times.floor);
  const oursMs = median(times.ours);
  const classicMs = median(times.classic);
  return {
    size,
    scene: scene.name,
    floorMs,
    oursMs,
    classicMs,
    oursOverFloor: oursMs / floorMs,
    oursOverClassic: oursMs / classicMs,
  };
}

/** The default scene with one setting changed at a time: what each feature costs. */
const FEATURES: { name: string; query: string }[] = [
  { name: 'defaults (aa, highlights, shadows, nearest)', query: '' },
  { name: 'aa=0', query: 'aa=0' },
  { name: 'shadows=0', query: 'shadows=0' },
  { name: 'specular=0', query: 'specular=0' },
  { name: 'filter=trilinear', query: 'filter=trilinear' },
  { name: 'filter=anisotropic', query: 'filter=anisotropic' },
  { name: 'texture=0', query: 'texture=0' },
  { name: 'all off (seed features only)', query: 'aa=0&shadows=0&specular=0' },
];

interface FeatureRow {
  feature: string;
  floorMs: number;
  ms: number;
  overFloor: number;
  overDefaults: number;
}

async function measureFeatures(session: BrowserSession, size: number): Promise<FeatureRow[]> {
  const app = await session.open(`size=${size}x${size}&animate=0&stats=0`);
  const times = await app.page.evaluate(
    async (features, rounds, warmUp) => {
      const t = window.torusApp;
      const result: { floor: number[]; frames: number[][] } = { floor: [], frames: features.map(() => []) };
      for (let k = 0; k < warmUp + rounds; k++) {
        const f = await t.debug.floorFrame();
        if (k >= warmUp) result.floor.push(f);
        for (let i = 0; i < features.length; i++) {
          const params = Object.fromEntries(new URLSearchParams(features[i] ?? ''));
          await t.set({ aa: '1', shadows: '1', specular: '1', filter: 'nearest', texture: '1', ...params });
          const ms = await t.frame();
          if (k >= warmUp) result.frames[i]?.push(ms);
        }
      }
      return result;
    },
    FEATURES.map((f) => f.query),
    Math.max(3, Math.floor(ROUNDS / 2)),
    WARM_UP,
  );
  if (app.problems.length > 0) throw new Error(app.problems.join('\n'));
  await app.page.close();
  const floorMs = median(times.floor);
  const defaults = median(times.frames[0] ?? []);
  return FEATURES.map((f, i) => {
    const ms = median(times.frames[i] ?? []);
    return { feature: f.name, floorMs, ms, overFloor: ms / floorMs, overDefaults: ms / defaults };
  });
}

async function measureSolvers(session: BrowserSession) {
  const [width, height] = SOLVER_RAYS;
  const app = await session.open('size=256x256&animate=0&stats=0');
  const result = await app.page.evaluate(
    async (w, h, rounds) => {
      const debug = window.torusApp.debug;
      const ours: number[] = [];
      const classic: number[] = [];
      let timing = '';
      for (let k = 0; k <= rounds; k++) {
        const a = await debug.benchSolver(w, h, 'robust');
        const b = await debug.benchSolver(w, h, 'classic');
        if (k > 0) {
          ours.push(a.milliseconds);
          classic.push(b.milliseconds);
        }
        timing = a.timing;
      }
      return { ours, classic, timing };
    },
    width,
    height,
    Math.max(3, Math.floor(ROUNDS / 3)),
  );
  if (app.problems.length > 0) throw new Error(app.problems.join('\n'));
  await app.page.close();
  const rays = width * height;
  const oursMs = median(result.ours);
  const classicMs = median(result.classic);
  return {
    rays,
    timing: result.timing,
    oursMs,
    classicMs,
    oursRaysPerSecond: rays / (oursMs / 1000),
    classicRaysPerSecond: rays / (classicMs / 1000),
  };
}

async function measureFirstFrame(session: BrowserSession): Promise<number> {
  const samples: number[] = [];
  for (let k = 0; k < 3; k++) {
    const app = await session.open('', { waitReady: false });
    samples.push(
      await app.page.evaluate(async () => {
        await window.torusApp.ready;
        return performance.now();
      }),
    );
    await app.page.close();
  }
  return median(samples);
}

/**
 * Gzipped bytes of the production JS: what index.html loads for the first frame (its module
 * script and any preloads), and the chunks loaded only on use (the video recorder).
 */
function productionJsGzipBytes(): { firstFrame: number; onUse: number } {
  const dir = resolve(DIST, 'assets');
  const html = readFileSync(resolve(DIST, 'index.html'), 'utf8');
  const loaded = new Set([...html.matchAll(/(?:src|href)="\.\/assets\/([^"]+\.js)"/g)].map((m) => m[1]));
  const sizes = { firstFrame: 0, onUse: 0 };
  for (const f of readdirSync(dir).filter((name) => name.endsWith('.js'))) {
    sizes[loaded.has(f) ? 'firstFrame' : 'onUse'] += gzipSync(readFileSync(resolve(dir, f))).length;
  }
  return sizes;
}

const session = await BrowserSession.start();
try {
  const version = await session.browser.version();
  console.log(
    `Benchmark (${quick ? 'quick' : 'full'}): ${version}, WebGPU on SwiftShader, ${ROUNDS} interleaved rounds after ${WARM_UP} warm-up.`,
  );
  console.log('Method: median GPU time per frame from timestamp queries; floor = constant-colour full-screen pass;');
  console.log(
    'baseline = classic closed-form solver (solver=classic), both in the same page, interleaved with ours.\n',
  );
  const frames: FrameRow[] = [];
  for (const size of SIZES) for (const scene of SCENES) frames.push(await measureFrames(session, size, scene));
  console.log('| size | scene | floor ms | ours ms | classic ms | ours / floor | ours / classic |');
  console.log('|---|---|---:|---:|---:|---:|---:|');
  for (const r of frames) {
    console.log(
      `| ${r.size}² | ${r.scene} | ${r.floorMs.toFixed(2)} | ${r.oursMs.toFixed(2)} | ${r.classicMs.toFixed(2)} | ${r.oursOverFloor.toFixed(2)} | ${r.oursOverClassic.toFixed(2)} |`,
    );
  }
  const features = await measureFeatures(session, SIZES[0] ?? 512);
  console.log(`\nWhat each feature costs (${SIZES[0]}², default scene, one setting changed at a time):`);
  console.log('| setting | ms | / floor | / defaults |');
  console.log('|---|---:|---:|---:|');
  for (const f of features)
    console.log(`| ${f.feature} | ${f.ms.toFixed(2)} | ${f.overFloor.toFixed(2)} | ${f.overDefaults.toFixed(2)} |`);
  const solvers = await measureSolvers(session);
  console.log(`\nSolver alone (compute pass, ${solvers.rays} rays of the default view, ${solvers.timing}):`);
  console.log(
    `  ours    ${solvers.oursMs.toFixed(2)} ms = ${(solvers.oursRaysPerSecond / 1e6).toFixed(1)} M intersections/s`,
  );
  console.log(
    `  classic ${solvers.classicMs.toFixed(2)} ms = ${(solvers.classicRaysPerSecond / 1e6).toFixed(1)} M intersections/s`,
  );
  const firstFrameMs = await measureFirstFrame(session);
  const js = productionJsGzipBytes();
  const jsGzipBytes = js.firstFrame;
  console.log(`\nNavigation to first frame (torusApp.ready, median of 3): ${firstFrameMs.toFixed(0)} ms`);
  console.log(
    `Production JS, gzipped: ${(jsGzipBytes / 1024).toFixed(1)} kB for the first frame, ${(js.onUse / 1024).toFixed(1)} kB loaded on use`,
  );
  const output = resolve(import.meta.dirname, '../tests/output');
  mkdirSync(output, { recursive: true });
  writeFileSync(
    resolve(output, 'bench.json'),
    `${JSON.stringify({ browser: version, quick, rounds: ROUNDS, warmUp: WARM_UP, frames, features, solvers, firstFrameMs, jsGzipBytes, jsOnUseGzipBytes: js.onUse }, null, 2)}\n`,
  );
  console.log(`\nWrote tests/output/bench.json`);
} finally {
  await session.close();
}
