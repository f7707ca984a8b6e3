// WGSL assembly: the shader files are concatenated in dependency order (WGSL has no includes),
// and compiler messages are mapped back to the file and line they came from.

import aaEdges from '../../shaders/aa-edges.wgsl?raw';
import aaQuads from '../../shaders/aa-quads.wgsl?raw';
import bindings from '../../shaders/bindings.wgsl?raw';
import cameraRay from '../../shaders/camera-ray.wgsl?raw';
import classicTorus from '../../shaders/classic-torus.wgsl?raw';
import constantColour from '../../shaders/constant-colour.wgsl?raw';
import fullscreen from '../../shaders/fullscreen.wgsl?raw';
import mipmap from '../../shaders/mipmap.wgsl?raw';
import render from '../../shaders/render.wgsl?raw';
import shading from '../../shaders/shading.wgsl?raw';
import solverBench from '../../shaders/solver-bench.wgsl?raw';
import torusIntersect from '../../shaders/torus-intersect.wgsl?raw';
import torusShadow from '../../shaders/torus-shadow.wgsl?raw';
import torusSurface from '../../shaders/torus-surface.wgsl?raw';

export interface ShaderPart {
  readonly file: string;
  readonly code: string;
}

export interface SourceLocation {
  readonly file: string;
  readonly line: number;
}

export interface AssembledShader {
  readonly code: string;
  /** File and line of a 1-based line of `code`. */
  locate(line: number): SourceLocation;
}

const part = (file: string, code: string): ShaderPart => ({ file: `shaders/${file}`, code });

export const RENDER_SHADER_PARTS: readonly ShaderPart[] = [
  part('bindings.wgsl', bindings),
  part('fullscreen.wgsl', fullscreen),
  part('aa-quads.wgsl', aaQuads),
  part('camera-ray.wgsl', cameraRay),
  part('torus-intersect.wgsl', torusIntersect),
  part('classic-torus.wgsl', classicTorus),
  part('torus-surface.wgsl', torusSurface),
  part('torus-shadow.wgsl', torusShadow),
  part('shading.wgsl', shading),
  part('render.wgsl', render),
];

/** The solver benchmark: intersections alone, in a compute pass. */
export const SOLVER_BENCH_SHADER_PARTS: readonly ShaderPart[] = [
  part('bindings.wgsl', bindings),
  part('camera-ray.wgsl', cameraRay),
  part('torus-intersect.wgsl', torusIntersect),
  part('classic-torus.wgsl', classicTorus),
  part('solver-bench.wgsl', solverBench),
];

/** Anti-aliasing edge pass: lists the edge pixels for the supersampling pass. */
export const EDGE_SHADER_PARTS: readonly ShaderPart[] = [
  part('bindings.wgsl', bindings),
  part('aa-edges.wgsl', aaEdges),
];

/** Mip generation: a full-screen triangle averaging the level above. */
export const MIPMAP_SHADER_PARTS: readonly ShaderPart[] = [
  part('bindings.wgsl', bindings),
  part('fullscreen.wgsl', fullscreen),
  part('mipmap.wgsl', mipmap),
];

/** The benchmark floor: a full-screen triangle of one colour. */
export const FLOOR_SHADER_PARTS: readonly ShaderPart[] = [
  part('fullscreen.wgsl', fullscreen),
  part('constant-colour.wgsl', constantColour),
];

export function assembleShader(parts: readonly ShaderPart[]): AssembledShader {
  const starts: { file: string; first: number; count: number }[] = [];
  const chunks: string[] = [];
  let next = 1;
  for (const { file, code } of parts) {
    const text = code.endsWith('\n') ? code : `${code}\n`;
    const count = text.split('\n').length - 1;
    starts.push({ file, first: next, count });
    chunks.push(text);
    next += count;
  }
  return {
    code: chunks.join(''),
    locate(line: number): SourceLocation {
      const found = starts.find((s) => line >= s.first && line < s.first + s.count);
      return found ? { file: found.file, line: line - found.first + 1 } : { file: 'shader', line };
    },
  };
}

export class ShaderCompileError extends Error {
  constructor(readonly messages: readonly string[]) {
    super(`WGSL compilation failed:\n${messages.join('\n')}`);
    this.name = 'ShaderCompileError';
  }
}

/** Compiler messages as `file:line:column: type: text`. */
export function describeCompilation(shader: AssembledShader, messages: readonly GPUCompilationMessage[]): string[] {
  return messages.map((m) => {
    const where = m.lineNum > 0 ? shader.locate(m.lineNum) : { file: 'shader', line: 0 };
    return `${where.file}:${where.line}:${m.linePos}: ${m.type}: ${m.message}`;
  });
}

/** Compiles `shader`; throws ShaderCompileError naming file and line when it has errors. */
export async function compileShader(
  device: GPUDevice,
  label: string,
  shader: AssembledShader,
): Promise<GPUShaderModule> {
  device.pushErrorScope('validation');
  const module = device.createShaderModule({ label, code: shader.code });
  const info = await module.getCompilationInfo();
  const validation = await device.popErrorScope();
  const errors = info.messages.filter((m) => m.type === 'error');
  if (errors.length > 0) throw new ShaderCompileError(describeCompilation(shader, errors));
  if (validation) throw new ShaderCompileError([`${label}: ${validation.message}`]);
  return module;
}
