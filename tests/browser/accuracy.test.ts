// Accuracy stress suite: every scene of stress-scenes.ts and family-scenes.ts rendered in the `normal` view with the
// robust solver and with the classic closed-form baseline, each pixel compared with the float64
// reference (tests/oracles/reference-tracer.ts). Ours must have 0 wrong pixels in every scene; the
// baseline's counts are printed beside them and written to tests/output/accuracy.md
// (`npm run golden:update` also refreshes the table in docs/accuracy.md).

import { readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { renderReference } from '../oracles/reference-tracer';
import { encodeSrgbColour } from '../../src/scene/colour';
import { BACKGROUND } from '../../src/scene/look';
import { scoreCoverage, scoreNormals, wrong, type Score } from './support/accuracy';
import { BrowserSession, type AppPage } from './support/browser-session';
import { OUTPUT_DIR, ROOT_DIR, UPDATING, saveScreenshot } from './support/golden';
import { assertNotBlank, readCanvas, writePng } from './support/images';
import { FAMILY_SCENES } from './support/family-scenes';
import { STRESS_SCENES, sceneParams } from './support/stress-scenes';

/** The ring tori's stress scenes, then the rest of the family's. */
const SCENES = [...STRESS_SCENES, ...FAMILY_SCENES];

let session: BrowserSession;
let app: AppPage;
const rows: { name: string; what: string; ours: Score; classic: Score }[] = [];

beforeAll(async () => {
  session = await BrowserSession.start();
  app = await session.open('size=240x180&animate=0&view=normal');
});

afterAll(async () => {
  await session?.close();
  if (rows.length === 0) return;
  const table = accuracyTable(rows);
  console.log(
    `\nAccuracy against the float64 reference (wrong = false hits + false misses + normals > 2° off):\n${table}`,
  );
  mkdirSync(OUTPUT_DIR, { recursive: true });
  writeFileSync(resolve(OUTPUT_DIR, 'accuracy.md'), `${table}\n`);
  if (UPDATING && rows.length === SCENES.length) updateDocsTable(table);
});

function accuracyTable(list: typeof rows): string {
  const cell = (s: Score) => `${wrong(s)} (${s.falseHits} / ${s.falseMisses} / ${s.normalsOff})`;
  const lines = [
    '| scene | what | pixels | hits | ambiguous | ours: wrong (FH / FM / N) | ours: max normal error | classic: wrong (FH / FM / N) | classic: wrong ÷ reference hits |',
    '|---|---|---:|---:|---:|---:|---:|---:|---:|',
    ...list
      .map(({ name, what, ours, classic }) =>
        [
          name,
          what,
          ours.pixels,
          ours.hits + ours.normalsOff + ours.falseMisses,
          ours.ambiguous,
          cell(ours),
          `${ours.maxNormalError.toFixed(2)}°`,
          cell(classic),
          `${((100 * wrong(classic)) / Math.max(1, classic.hits + classic.normalsOff + classic.falseMisses)).toFixed(1)} %`,
        ].join(' | '),
      )
      .map((line) => `| ${line} |`),
  ];
  const totalOurs = list.reduce((n, r) => n + wrong(r.ours), 0);
  const totalClassic = list.reduce((n, r) => n + wrong(r.classic), 0);
  lines.push(`| **all ${list.length} scenes** | | | | | **${totalOurs}** | | **${totalClassic}** | |`);
  return lines.join('\n');
}

function updateDocsTable(table: string): void {
  const path = resolve(ROOT_DIR, 'docs/accuracy.md');
  const text = readFileSync(path, 'utf8');
  const begin = '<!-- accuracy-table:begin -->';
  const end = '<!-- accuracy-table:end -->';
  const at = text.indexOf(begin);
  const until = text.indexOf(end);
  if (at < 0 || until < 0) throw new Error(`${path} lacks the ${begin} … ${end} markers`);
  writeFileSync(path, `${text.slice(0, at + begin.length)}\n${table}\n${text.slice(until)}`);
}

/** The shaded view with one ray per pixel and a plain colour, so that a hit never shows the background's colour. */
const SHADED_PLAIN = { view: 'shaded', aa: '0', texture: '0', shadows: '0', specular: '0' };
const BACKGROUND_BYTES = encodeSrgbColour(BACKGROUND).map((c) => Math.round(c * 255)) as [number, number, number];

async function render(params: Record<string, string>) {
  await app.page.evaluate((p) => window.torusApp.set(p), params);
  return readCanvas(app.page);
}

describe('accuracy stress suite', () => {
  it(`has at least 20 scenes of ring tori and 12 of the rest of the family (${STRESS_SCENES.length}, ${FAMILY_SCENES.length})`, () => {
    expect(STRESS_SCENES.length).toBeGreaterThanOrEqual(20);
    expect(FAMILY_SCENES.length).toBeGreaterThanOrEqual(12);
  });

  for (const scene of SCENES) {
    it(`${scene.name}: ${scene.what}: 0 wrong pixels`, async () => {
      const reference = renderReference(scene);
      // The published closed form has no cut: it is scored on the torus it draws, the whole one.
      const classicReference = scene.cut ? renderReference({ ...scene, cut: false }) : reference;
      const oursImage = await render(sceneParams(scene, 'robust'));
      const classicImage = await render(sceneParams(scene, 'classic'));
      // The shaded pipeline is a pipeline of its own: its coverage must agree as well.
      const shadedImage = await render({ ...sceneParams(scene, 'robust'), ...SHADED_PLAIN });
      const shaded = scoreCoverage(shadedImage, reference, BACKGROUND_BYTES);
      assertNotBlank(oursImage);
      const ours = scoreNormals(oursImage, reference);
      const classic = scoreNormals(classicImage, classicReference);
      rows.push({ name: scene.name, what: scene.what, ours: ours.score, classic: classic.score });
      saveScreenshot(`accuracy-${scene.name}`, oursImage);
      writePng(resolve(OUTPUT_DIR, 'accuracy', `${scene.name}.ours-mistakes.png`), ours.marks);
      writePng(resolve(OUTPUT_DIR, 'accuracy', `${scene.name}.classic-mistakes.png`), classic.marks);
      expect(ours.score.hits, 'the scene has decided hits to check').toBeGreaterThan(0);
      expect(ours.score).toMatchObject({ falseHits: 0, falseMisses: 0, normalsOff: 0 });
      expect(shaded, 'the shaded picture’s false hits and misses').toEqual({ falseHits: 0, falseMisses: 0 });
    });
  }
});
