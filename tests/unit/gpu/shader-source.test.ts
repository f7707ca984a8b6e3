// Shader assembly: compiler lines map back to the file and line they came from, and every
// shader file is part of the render shader.

import { readdirSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { DISAGREEMENT_SHADER_PARTS } from '../../../src/features/compare/disagreement-pass';
import { PEER_SHADER_PARTS } from '../../../src/features/diagnostics/peer';
import { INSPECT_SHADER_PARTS } from '../../../src/features/inspector/ray-pass';
import {
  EDGE_SHADER_PARTS,
  MIPMAP_SHADER_PARTS,
  RENDER_SHADER_PARTS,
  UPSCALE_SHADER_PARTS,
  assembleShader,
  describeCompilation,
  pipelineConstants,
} from '../../../src/gpu/shader-source';
import { SOLVER_BENCH_SHADER_PARTS } from '../../../src/features/diagnostics/solver-bench';
import { MARCH_STEPS, MARCH_STEPS_AFTER } from '../../../src/scene/solver-constants';

const PROGRAMS = [
  RENDER_SHADER_PARTS,
  SOLVER_BENCH_SHADER_PARTS,
  MIPMAP_SHADER_PARTS,
  EDGE_SHADER_PARTS,
  UPSCALE_SHADER_PARTS,
  PEER_SHADER_PARTS,
  INSPECT_SHADER_PARTS,
  DISAGREEMENT_SHADER_PARTS,
];

/** `@group(g) @binding(b)` declarations of a part, as [g, b] pairs. */
const bindingsOf = (code: string) =>
  [...code.matchAll(/@group\((\d+)\)\s*@binding\((\d+)\)/g)].map((m) => [Number(m[1]), Number(m[2])] as const);

describe('assembleShader', () => {
  const shader = assembleShader([
    { file: 'shaders/a.wgsl', code: 'line a1\nline a2\n' },
    { file: 'shaders/b.wgsl', code: 'line b1\nline b2\nline b3' },
  ]);

  it('concatenates the parts with a newline after each', () => {
    expect(shader.code).toBe('line a1\nline a2\nline b1\nline b2\nline b3\n');
  });

  it('locates every line in its own file', () => {
    expect(shader.locate(1)).toEqual({ file: 'shaders/a.wgsl', line: 1 });
    expect(shader.locate(2)).toEqual({ file: 'shaders/a.wgsl', line: 2 });
    expect(shader.locate(3)).toEqual({ file: 'shaders/b.wgsl', line: 1 });
    expect(shader.locate(5)).toEqual({ file: 'shaders/b.wgsl', line: 3 });
  });

  it('reports compiler messages as file:line:column', () => {
    const message = {
      lineNum: 4,
      linePos: 7,
      type: 'error',
      message: 'unresolved identifier',
      offset: 0,
      length: 1,
    } as GPUCompilationMessage;
    expect(describeCompilation(shader, [message])).toEqual(['shaders/b.wgsl:2:7: error: unresolved identifier']);
  });

  it("uses every file in shaders/ and the features' WGSL in a shader program", () => {
    const root = new URL('../../../', import.meta.url);
    const wgsl = (folder: string) =>
      readdirSync(new URL(folder, root))
        .filter((f) => f.endsWith('.wgsl'))
        .map((f) => `${folder}${f}`);
    const features = readdirSync(new URL('src/features/', root)).map((name) => `src/features/${name}/`);
    const files = [wgsl('shaders/'), ...features.map(wgsl)].flat();
    const used = new Set(PROGRAMS.flat().map((p) => p.file));
    expect([...used].sort()).toEqual(files.sort());
  });

  it('declares the shared group 0 in bindings.wgsl alone wherever a program includes it', () => {
    for (const program of PROGRAMS) {
      if (!program.some((p) => p.file === 'shaders/bindings.wgsl')) continue;
      for (const part of program) {
        if (part.file === 'shaders/bindings.wgsl') continue;
        expect(
          bindingsOf(part.code).filter(([group]) => group === 0),
          part.file,
        ).toEqual([]);
      }
    }
  });

  it('gives each pass of the picture its own binding numbers in group 1', () => {
    const group1 = RENDER_SHADER_PARTS.flatMap((p) =>
      bindingsOf(p.code)
        .filter(([group]) => group === 1)
        .map(([, b]) => b),
    );
    expect(group1.length).toBeGreaterThan(0);
    expect(new Set(group1).size).toBe(group1.length);
  });

  it('finds the override declarations, and passes a pipeline only the constants its module declares', () => {
    const declaring = assembleShader([
      { file: 'a.wgsl', code: 'override A: f32 = 1.0;\nconst B = 2;\noverride C: bool = true;\n' },
    ]);
    expect([...declaring.overrides].sort()).toEqual(['A', 'C']);
    expect(pipelineConstants(declaring, { A: 1, B: 2, C: 0 })).toEqual({ A: 1, C: 0 });
  });
});

describe('the straight-line march', () => {
  it('takes the MARCH_STEPS and MARCH_STEPS_AFTER steps that the CPU twin takes', () => {
    const march = SOLVER_BENCH_SHADER_PARTS.find((p) => p.file === 'shaders/torus-march.wgsl')?.code ?? '';
    expect(march.match(/= marchStep\(first\d, q\.cut0, true/g)?.length).toBe(MARCH_STEPS);
    expect(march.match(/= marchStep\(last\d, end, forward/g)?.length).toBe(MARCH_STEPS_AFTER);
  });
});
