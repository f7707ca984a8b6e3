// npm run bench [-- --quick]: what the ray tracer costs in headless Chromium (WebGPU on
// SwiftShader), against the production build. Every frame figure is GPU time from timestamp
// queries (start of a frame's first pass to the end of its last), the median of interleaved
// rounds in one page, printed beside the peer: a plain page's classic closed-form solve and
// Lambert light over the whole canvas (torusApp.debug.peerFrame()), what most WebGPU and WebGL
// tori do. Then what anti-aliasing and shadows cost, the solver alone against the classic solver
// in compute passes, the moving picture (frame rate and PSNR against the still picture, beside a
// trivial pass and the peer) in a 1280×800 window and on a phone, the time from
// navigation to the first frame in fresh browsers, and the gzipped JS. Writes tests/output/bench.json.

import { mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { AppBrowser } from '../tools/browser/app-browser';
import { DIST } from '../tools/browser/static-server';
import { measureFirstUse } from './bench/first-use';
import { MOVING_CASES, measureMoving, type MovingResult } from './bench/moving-picture';

const quick = process.argv.includes('--quick');
const ROUNDS = quick ? 5 : 15;
const WARM_UP = 2;
/** Canvas sizes of the frame table: squares, and the desktop's picture (a 1280×800 window beside the panel). */
const SIZES: readonly (readonly [number, number])[] = quick
  ? [[512, 512]]
  : [
      [512, 512],
      [944, 750],
      [1024, 1024],
    ];
const SOLVER_RAYS: readonly [number, number] = quick ? [1024, 1024] : [2048, 2048];
const ANIMATION_SECONDS = quick ? 3 : 5;
/** Fresh browsers for the start's figures: the quick run (CI's) shows that it works, the full one measures. */
const STARTS = quick ? 1 : 3;

/** The app's own first view (frozen at time 0: a query without spinAxis would be an older link), the torus filling the screen, and a far view. */
const SCENES: { name: string; query: string }[] = [
  { name: 'default', query: 'spinAxis=torus' },
  { name: 'close-up', query: 'eye=0.3,0.55,1.2&target=0.3,0.2,0' },
  { name: 'far', query: 'eye=0,1000,1732&fov=0.08' },
];
const BASIC_PICTURE = { aa: '0', shadows: '0', specular: '0' };
const DEFAULTS = { aa: '1', shadows: '1', specular: '1' };

const median = (values: number[]): number => {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)] ?? Number.NaN;
};

interface FrameRow {
  size: string;
  scene: string;
  peerMs: number;
  basicMs: number;
  defaultsMs: number;
  noAaMs: number;
  noShadowsMs: number;
}

/** Peer, the basic picture, the defaults and the defaults without AA or shadows, interleaved. */
async function measureFrames(
  session: AppBrowser,
  [width, height]: readonly [number, number],
  scene: (typeof SCENES)[number],
): Promise<FrameRow> {
  const size = width === height ? `${width}²` : `${width}×${height}`;
  const app = await session.open(`size=${width}x${height}&animate=0&stats=0${scene.query ? `&${scene.query}` : ''}`);
  const settings = [BASIC_PICTURE, DEFAULTS, { ...DEFAULTS, aa: '0' }, { ...DEFAULTS, shadows: '0' }];
  const times = await app.page.evaluate(
    async (rounds, warmUp, variants) => {
      // No named helpers in here: the script runner would wrap them in a helper the page lacks.
      const t = window.torusApp;
      const peer: number[] = [];
      const frames: number[][] = variants.map(() => []);
      for (let k = 0; k < warmUp + rounds; k++) {
        const p = await t.debug.peerFrame();
        if (k >= warmUp) peer.push(p);
        for (let i = 0; i < variants.length; i++) {
          await t.set(variants[i] ?? {});
          const ms = await t.frame();
          if (k >= warmUp) frames[i]?.push(ms);
        }
      }
      return { peer, frames };
    },
    ROUNDS,
    WARM_UP,
    settings,
  );
  if (app.problems.length > 0) throw new Error(app.problems.join('\n'));
  await app.page.close();
  const [basic = [], defaults = [], noAa = [], noShadows = []] = times.frames;
  return {
    size,
    scene: scene.name,
    peerMs: median(times.peer),
    basicMs: median(basic),
    defaultsMs: median(defaults),
    noAaMs: median(noAa),
    noShadowsMs: median(noShadows),
  };
}

async function measureSolvers(session: AppBrowser) {
  const [width, height] = SOLVER_RAYS;
  const app = await session.open('size=256x256&animate=0&stats=0');
  const result = await app.page.evaluate(
    async (w, h, rounds) => {
      const debug = window.torusApp.debug;
      const ours: number[] = [];
      const classic: number[] = [];
      let timing = '';
      let undecided = 0;
      for (let k = 0; k <= rounds; k++) {
        const a = await debug.benchSolver(w, h, 'robust');
        const b = await debug.benchSolver(w, h, 'classic');
        if (k > 0) {
          ours.push(a.milliseconds);
          classic.push(b.milliseconds);
        }
        timing = a.timing;
        undecided = a.undecided;
      }
      return { ours, classic, timing, undecided };
    },
    width,
    height,
    Math.max(3, ROUNDS),
  );
  if (app.problems.length > 0) throw new Error(app.problems.join('\n'));
  await app.page.close();
  const rays = width * height;
  const oursMs = median(result.ours);
  const classicMs = median(result.classic);
  return {
    rays,
    timing: result.timing,
    undecided: result.undecided,
    oursMs,
    classicMs,
    throughputRatio: classicMs / oursMs,
  };
}

/** The start's performance marks (src/app/torus-app.ts and gpu-scene.ts), in the order they come. */
const START_MARKS = ['torus:gpu-device', 'torus:gpu-session', 'torus:pattern', 'torus:first-frame'] as const;

type StartTimes = Partial<Record<(typeof START_MARKS)[number], number>> & { ready: number };

/** Navigation to each start mark and to torusApp.ready, each in a browser launched afresh (cold shader cache). */
async function measureFirstFrame(): Promise<StartTimes[]> {
  const samples: StartTimes[] = [];
  for (let k = 0; k < STARTS; k++) {
    const fresh = await AppBrowser.start();
    try {
      const app = await fresh.open('', { waitReady: false });
      samples.push(
        await app.page.evaluate(async (names) => {
          await window.torusApp.ready;
          const times: Record<string, number> = { ready: performance.now() };
          for (const name of names) {
            const mark = performance.getEntriesByName(name, 'mark')[0];
            if (mark) times[name] = mark.startTime;
          }
          return times as StartTimes;
        }, START_MARKS),
      );
    } finally {
      await fresh.close();
    }
  }
  return samples;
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

const ratio = (a: number, b: number) => (a / b).toFixed(2);
const share = (without: number, whole: number) => `${(100 * (1 - without / whole)).toFixed(0)} %`;

const session = await AppBrowser.start();
try {
  const version = await session.browser.version();
  console.log(
    `Benchmark (${quick ? 'quick' : 'full'}): ${version}, WebGPU on SwiftShader, ${ROUNDS} interleaved rounds after ${WARM_UP} warm-up.`,
  );
  console.log(
    'Method: median GPU time per frame from timestamp queries (first pass start to last pass end), in one page,',
  );
  console.log("interleaved with the peer: a plain page's classic closed-form solve + Lambert over the whole canvas.\n");
  const frames: FrameRow[] = [];
  for (const size of SIZES) for (const scene of SCENES) frames.push(await measureFrames(session, size, scene));
  console.log(
    '| size | scene | peer ms | basic picture ms | ÷ peer | defaults ms | ÷ peer | AA share | shadows share |',
  );
  console.log('|---|---|---:|---:|---:|---:|---:|---:|---:|');
  for (const r of frames) {
    console.log(
      `| ${r.size} | ${r.scene} | ${r.peerMs.toFixed(2)} | ${r.basicMs.toFixed(2)} | ${ratio(r.basicMs, r.peerMs)} | ${r.defaultsMs.toFixed(2)} | ${ratio(r.defaultsMs, r.peerMs)} | ${share(r.noAaMs, r.defaultsMs)} | ${share(r.noShadowsMs, r.defaultsMs)} |`,
    );
  }
  console.log('(basic picture: aa=0&shadows=0&specular=0; AA and shadows share: 1 - frame without it ÷ default frame)');

  const solvers = await measureSolvers(session);
  console.log(`\nSolver alone (compute passes, ${solvers.rays} rays of the default view, ${solvers.timing}):`);
  console.log(
    `  ours    ${solvers.oursMs.toFixed(2)} ms (march for every ray, full search for the ${solvers.undecided} it left undecided)`,
  );
  console.log(`  classic ${solvers.classicMs.toFixed(2)} ms`);
  console.log(`  ours' throughput ÷ classic's: ${solvers.throughputRatio.toFixed(2)}`);

  const moving: MovingResult[] = [];
  for (const c of quick ? MOVING_CASES.slice(0, 1) : MOVING_CASES)
    moving.push(await measureMoving(session, c, ANIMATION_SECONDS));
  console.log(
    `\nMoving picture, default settings, 1280×800 window unless named: loop frames on screen per second over ${ANIMATION_SECONDS} s once its quality settled (wall clock, no copy armed);`,
  );
  console.log(
    'PSNR: RGB bytes of the whole canvas, 10 loop frames (debug.loopFrame()) against the full-quality picture of the same state, median (worst).',
  );
  console.log('Beside it, in the same page: a trivial pass (clearing alone) and the peer, one per animation frame.');
  console.log('Targets: ratio 1 ≥ 20 fps at ≥ 36 dB; ratio 2 and the phone ≥ 15 fps at ≥ 33 dB.\n');
  console.log('| case | canvas | fps | loop quality | PSNR dB | trivial pass fps | peer fps |');
  console.log('|---|---|---:|---|---:|---:|---:|');
  for (const m of moving) {
    const quality = `scale ${m.quality.scale.toFixed(2)}${m.quality.antialias ? '' : ', no AA'}`;
    console.log(
      `| ${m.name} | ${m.canvas.join('×')} | ${m.fps.toFixed(1)} | ${quality} | ${m.psnrMedian.toFixed(1)} (${m.psnrWorst.toFixed(1)}) | ${m.trivialFps.toFixed(1)} | ${m.peerFps.toFixed(1)} |`,
    );
  }

  const firstUses = quick ? null : await measureFirstUse(session);
  const firstUse = firstUses?.uses ?? [];
  if (firstUses) {
    console.log(
      "\nA control's first use (the full run only): set() to the end of the first frame showing it, 944×750, time frozen, page open 10 s;",
    );
    console.log('against the same change made again. Target: first ≤ again + 100 ms.');
    const built = firstUses.builtAheadSeconds.map((s) => (s === null ? 'not within 10 s' : `${s.toFixed(1)} s`));
    console.log(
      `Medians of ${firstUses.builtAheadSeconds.length} fresh pages; building ahead finished after ready in ${built.join(', ')}.\n`,
    );
    console.log('| change | first ms | again ms | first − again |');
    console.log('|---|---:|---:|---:|');
    for (const u of firstUse) {
      console.log(
        `| ${u.name} | ${u.firstMs.toFixed(0)} | ${u.againMs.toFixed(0)} | ${(u.firstMs - u.againMs).toFixed(0)} |`,
      );
    }
  }

  const firstFrames = await measureFirstFrame();
  const js = productionJsGzipBytes();
  const startFigure = (name: keyof StartTimes): string => {
    const values = firstFrames.map((t) => t[name]).filter((v): v is number => v !== undefined);
    return `${median(values).toFixed(0)} ms [${values.map((v) => v.toFixed(0)).join(', ')}]`;
  };
  console.log(`\nStart, fresh browser each, from navigation (median of ${STARTS}):`);
  console.log(`  GPU device ${startFigure('torus:gpu-device')}; first pipelines ${startFigure('torus:gpu-session')}`);
  console.log(`  pattern texture ${startFigure('torus:pattern')}`);
  console.log(`  first full-quality frame ${startFigure('torus:first-frame')}; torusApp.ready ${startFigure('ready')}`);
  console.log(
    `Production JS, gzipped: ${(js.firstFrame / 1024).toFixed(1)} kB loaded for the first frame, ${(js.onUse / 1024).toFixed(1)} kB loaded on use`,
  );
  const output = resolve(import.meta.dirname, '../tests/output');
  mkdirSync(output, { recursive: true });
  writeFileSync(
    resolve(output, 'bench.json'),
    `${JSON.stringify({ browser: version, quick, rounds: ROUNDS, warmUp: WARM_UP, frames, solvers, moving, firstUse, firstFrames, js }, null, 2)}\n`,
  );
  console.log(`\nWrote tests/output/bench.json`);
} finally {
  await session.close();
}
