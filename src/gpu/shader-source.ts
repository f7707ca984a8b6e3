// WGSL assembly: the shader files are concatenated in dependency order (WGSL has no includes),
// and compiler messages are mapped back to the file and line they came from.

import aaEdges from '../../shaders/aa-edges.wgsl?raw';
import bindings from '../../shaders/bindings.wgsl?raw';
import cameraRay from '../../shaders/camera-ray.wgsl?raw';
import classicTorus from '../../shaders/classic-torus.wgsl?raw';
import fullscreen from '../../shaders/fullscreen.wgsl?raw';
import mipmap from '../../shaders/mipmap.wgsl?raw';
import picture from '../../shaders/picture.wgsl?raw';
import pixelList from '../../shaders/pixel-list.wgsl?raw';
import primary from '../../shaders/primary.wgsl?raw';
import refine from '../../shaders/refine.wgsl?raw';
import shading from '../../shaders/shading.wgsl?raw';
import supersample from '../../shaders/supersample.wgsl?raw';
import reshade from '../../shaders/reshade.wgsl?raw';
import torusCut from '../../shaders/torus-cut.wgsl?raw';
import torusMarch from '../../shaders/torus-march.wgsl?raw';
import torusQuartic from '../../shaders/torus-quartic.wgsl?raw';
import torusSearch from '../../shaders/torus-search.wgsl?raw';
import torusShadow from '../../shaders/torus-shadow.wgsl?raw';
import torusSurface from '../../shaders/torus-surface.wgsl?raw';
import upscale from '../../shaders/upscale.wgsl?raw';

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
  /** Names of the module's `override` declarations (pipeline constants). */
  readonly overrides: ReadonlySet<string>;
  /** File and line of a 1-based line of `code`. */
  locate(line: number): SourceLocation;
}

/** A WGSL file of `shaders/` and its text. */
export const part = (file: string, code: string): ShaderPart => ({ file: `shaders/${file}`, code });

/** A feature's own WGSL file, named by its path from the repository's root. */
export const featurePart = (path: string, code: string): ShaderPart => ({ file: path, code });

/** The solver: the quartic's set-up, the straight-line march and the full search. */
export const SOLVER_PARTS: readonly ShaderPart[] = [
  part('camera-ray.wgsl', cameraRay),
  part('torus-cut.wgsl', torusCut),
  part('torus-quartic.wgsl', torusQuartic),
  part('torus-march.wgsl', torusMarch),
  part('torus-search.wgsl', torusSearch),
  part('classic-torus.wgsl', classicTorus),
];

/** What one ray shows: the solver, the surface, the light and the picture's functions. */
export const PICTURE_PARTS: readonly ShaderPart[] = [
  ...SOLVER_PARTS,
  part('torus-surface.wgsl', torusSurface),
  part('torus-shadow.wgsl', torusShadow),
  part('shading.wgsl', shading),
  part('picture.wgsl', picture),
];

/** The torus picture: every render pass of a frame (primary, refine, supersample). */
export const RENDER_SHADER_PARTS: readonly ShaderPart[] = [
  part('bindings.wgsl', bindings),
  part('fullscreen.wgsl', fullscreen),
  part('pixel-list.wgsl', pixelList),
  ...PICTURE_PARTS,
  part('primary.wgsl', primary),
  part('refine.wgsl', refine),
  part('supersample.wgsl', supersample),
  part('reshade.wgsl', reshade),
];

/** Anti-aliasing edge pass: lists the blocks with edge pixels for the supersampling pass. */
export const EDGE_SHADER_PARTS: readonly ShaderPart[] = [
  part('pixel-list.wgsl', pixelList),
  part('aa-edges.wgsl', aaEdges),
];

/** The adaptive render scale's upscale from the traced part of a kept target. */
export const UPSCALE_SHADER_PARTS: readonly ShaderPart[] = [
  part('fullscreen.wgsl', fullscreen),
  part('upscale.wgsl', upscale),
];

/** Mip generation: a full-screen triangle averaging the level above. */
export const MIPMAP_SHADER_PARTS: readonly ShaderPart[] = [
  part('bindings.wgsl', bindings),
  part('fullscreen.wgsl', fullscreen),
  part('mipmap.wgsl', mipmap),
];

/** Shared by every module that binds the picture's resources (`shaders/bindings.wgsl`). */
export const BINDINGS_PART = part('bindings.wgsl', bindings);

/** The full-screen triangle's vertex stage. */
export const FULLSCREEN_PART = part('fullscreen.wgsl', fullscreen);

/** The camera ray of a pixel and the classic solver, for the benchmark's peer page. */
export const CLASSIC_PARTS: readonly ShaderPart[] = [
  part('camera-ray.wgsl', cameraRay),
  part('torus-cut.wgsl', torusCut),
  part('classic-torus.wgsl', classicTorus),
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
  const code = chunks.join('');
  return {
    code,
    overrides: new Set([...code.matchAll(/^override\s+(\w+)/gm)].map((m) => m[1] ?? '')),
    locate(line: number): SourceLocation {
      const found = starts.find((s) => line >= s.first && line < s.first + s.count);
      return found ? { file: found.file, line: line - found.first + 1 } : { file: 'shader', line };
    },
  };
}

/** The pipeline constants among `values` that `shader` declares (a pipeline may set no others). */
export function pipelineConstants(
  shader: AssembledShader,
  values: Readonly<Record<string, number>>,
): Record<string, number> {
  return Object.fromEntries(Object.entries(values).filter(([name]) => shader.overrides.has(name)));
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
