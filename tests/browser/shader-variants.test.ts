// Every shader variant the app can ask for compiles: the states that choose a variant (solver or
// the split of both, view, texture and filter, highlights, shadows, anti-aliasing, the tube's field, the cut) are
// crossed, and for each distinct variant the torus shader, its override values written in as
// constants, is compiled in the page (torusApp.debug.shaderErrors). Building a pipeline costs
// SwiftShader about a second, so real pipelines (the loop's reshade ones too) are built
// for a subset that holds every pair of two variant fields' values
// (torusApp.debug.buildVariants); a validation error rejects the build or reaches the console,
// which fails the test. Drawing them is the goldens' (tests/browser/goldens.test.ts).

import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { parseQuery } from '../../src/scene/params';
import { RENDER_SHADER_PARTS, type ShaderPart } from '../../src/gpu/shader-source';
import { overrideConstants, shaderVariant, variantKey, type ShaderVariant } from '../../src/scene/shader-variant';
import { FACTORED_FIELD_BELOW, FAT_TUBE_FROM } from '../../src/scene/solver-constants';
import { SOLVERS, VIEWS } from '../../src/scene/state';
import { BrowserSession, type AppPage } from './support/browser-session';

/** r for R = 1 in each of the tube's fields: thin (factored), ordinary, fat. */
const RADII = [FACTORED_FIELD_BELOW / 2, 0.4, (FAT_TUBE_FROM + 3) / 2];
const SWITCH = ['0', '1'];
/** Variants built per call, so that a slow machine shows its progress. */
const BATCH = 10;

/** The torus shader with `variant`'s override values written in as constants (the rest keep their defaults). */
function specialised(variant: ShaderVariant): ShaderPart[] {
  const values = overrideConstants(variant);
  const literal = (type: string, value: number): string =>
    type === 'bool' ? String(value !== 0) : type === 'u32' ? `${value}u` : type === 'i32' ? `${value}i` : String(value);
  return RENDER_SHADER_PARTS.map((part) => ({
    ...part,
    code: part.code.replace(
      /^override (\w+): (\w+) = ([^;]+);/gm,
      (_all, name: string, type: string, fallback: string) => {
        const value = values[name];
        return `const ${name}: ${type} = ${value === undefined ? fallback : literal(type, value)};`;
      },
    ),
  }));
}

/** Each field of a variant as "name=value", the field's three kinds as one. */
const facets = (variant: ShaderVariant): string[] =>
  Object.entries(variant)
    .filter(([name]) => name !== 'factoredField' && name !== 'fatTube')
    .map(([name, value]) => `${name}=${String(value)}`)
    .concat(`field=${variant.factoredField ? 'factored' : variant.fatTube ? 'fat' : 'quartic'}`);

/** A few variants that between them hold every pair of facets some variant holds (greedy). */
function pairwiseCover(all: readonly ShaderVariant[]): ShaderVariant[] {
  const pairsOf = (variant: ShaderVariant): string[] => {
    const f = facets(variant);
    return f.flatMap((a, i) => f.slice(i + 1).map((b) => `${a}&${b}`));
  };
  const uncovered = new Set(all.flatMap(pairsOf));
  const chosen: ShaderVariant[] = [];
  while (uncovered.size > 0) {
    let best = all[0]!;
    let gain = -1;
    for (const variant of all) {
      const g = pairsOf(variant).filter((p) => uncovered.has(p)).length;
      if (g > gain) [best, gain] = [variant, g];
    }
    chosen.push(best);
    for (const p of pairsOf(best)) uncovered.delete(p);
  }
  return chosen;
}

/** The crossing of every parameter a variant depends on, as URL values. */
function everyState(): Record<string, string>[] {
  const states: Record<string, string>[] = [{}];
  const axes: [string, readonly string[]][] = [
    ['solver', SOLVERS],
    ['view', VIEWS],
    ['texture', SWITCH],
    ['filter', ['nearest', 'linear']],
    ['specular', SWITCH],
    ['shadows', SWITCH],
    ['aa', SWITCH],
    ['r', RADII.map(String)],
    ['cut', SWITCH],
    ['compare', SWITCH],
  ];
  return axes.reduce(
    (crossed, [name, values]) => crossed.flatMap((state) => values.map((value) => ({ ...state, [name]: value }))),
    states,
  );
}

/** Each distinct variant, by the app's own key, with a state that asks for it. */
function everyVariant(): Map<string, { variant: ShaderVariant; params: Record<string, string> }> {
  const variants = new Map<string, { variant: ShaderVariant; params: Record<string, string> }>();
  for (const params of everyState()) {
    const variant = shaderVariant(parseQuery(new URLSearchParams(params).toString()).state);
    const key = variantKey(variant);
    if (!variants.has(key)) variants.set(key, { variant, params });
  }
  return variants;
}

let session: BrowserSession;
let app: AppPage;
beforeAll(async () => {
  session = await BrowserSession.start();
  app = await session.open('size=48x48&animate=0');
});
afterAll(async () => session?.close());

describe('shader variants', () => {
  const variants = everyVariant();

  it(`all ${variants.size} variants the app can ask for compile`, async () => {
    // The crossing reaches each view, solver, field and feature: far more than the goldens' 22 pictures.
    expect(variants.size).toBeGreaterThanOrEqual(120);
    const failed: string[] = [];
    for (const [key, { variant }] of variants) {
      const errors = await app.page.evaluate(
        (parts) => window.torusApp.debug.shaderErrors(parts),
        specialised(variant),
      );
      if (errors.length > 0) failed.push(`${key}: ${errors.join('; ')}`);
    }
    expect(failed).toEqual([]);
  });

  it('a pairwise cover of the variants builds its pipelines and validates', async () => {
    const cover = pairwiseCover([...variants.values()].map(({ variant }) => variant));
    const started = Date.now();
    for (let from = 0; from < cover.length; from += BATCH) {
      await app.page.evaluate((some) => window.torusApp.debug.buildVariants(some), cover.slice(from, from + BATCH));
    }
    console.log(
      `shader variants: ${cover.length} of ${variants.size} built as pipelines in ${(Date.now() - started) / 1000} s`,
    );
    expect(cover.length).toBeGreaterThan(0);
  });
});
