// Shader assembly: compiler lines map back to the file and line they came from, and every
// shader file is part of the render shader.

import { readdirSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  EDGE_SHADER_PARTS,
  FLOOR_SHADER_PARTS,
  MIPMAP_SHADER_PARTS,
  RENDER_SHADER_PARTS,
  SOLVER_BENCH_SHADER_PARTS,
  assembleShader,
  describeCompilation,
} from '../../../src/gpu/shader-source';

const PROGRAMS = [
  RENDER_SHADER_PARTS,
  FLOOR_SHADER_PARTS,
  SOLVER_BENCH_SHADER_PARTS,
  MIPMAP_SHADER_PARTS,
  EDGE_SHADER_PARTS,
];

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

  it('uses every file in shaders/ in a shader program', () => {
    const files = readdirSync(new URL('../../../shaders/', import.meta.url)).filter((f) => f.endsWith('.wgsl'));
    const used = new Set(PROGRAMS.flat().map((p) => p.file));
    expect([...used].sort()).toEqual(files.map((f) => `shaders/${f}`).sort());
  });

  it('declares every binding in bindings.wgsl only', () => {
    for (const part of PROGRAMS.flat()) {
      if (part.file === 'shaders/bindings.wgsl') continue;
      expect(part.code, part.file).not.toMatch(/@(group|binding)\(/);
    }
  });
});
