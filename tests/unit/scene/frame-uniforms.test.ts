// The TS side of the Frame uniforms holds to the WGSL struct: same fields, offsets, types and
// size; the enumerations and sizes shared by both languages match.

import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { RENDER_SHADER_PARTS, assembleShader } from '../../../src/gpu/shader-source';
import { overrideConstants, shaderVariant } from '../../../src/scene/shader-variant';
import { RESHADE_TILE } from '../../../src/gpu/render-targets';
import { FRAME_FIELDS, FRAME_SIZE, writeFrameUniforms, type FrameFieldValues } from '../../../src/scene/frame-uniforms';
import { DEFAULT_STATE, VIEWS } from '../../../src/scene/state';
import { wgslConstants, wgslStructLayout } from '../../support/wgsl-struct';

const bindings = readFileSync(new URL('../../../shaders/bindings.wgsl', import.meta.url), 'utf8');
const picture = readFileSync(new URL('../../../shaders/picture.wgsl', import.meta.url), 'utf8');
const reshade = readFileSync(new URL('../../../shaders/reshade.wgsl', import.meta.url), 'utf8');

describe('Frame uniform layout', () => {
  it('matches the WGSL struct field by field', () => {
    const layout = wgslStructLayout(bindings, 'Frame');
    expect(layout.fields.map((f) => [f.name, f.offset, f.type])).toEqual(
      Object.entries(FRAME_FIELDS).map(([name, field]) => [name, field.offset, field.type]),
    );
    expect(FRAME_SIZE).toBe(layout.size);
  });

  it('writes each field at its offset, matrices as columns', () => {
    const values = Object.fromEntries(
      Object.entries(FRAME_FIELDS).map(([name, { type }], k) => {
        const base = k * 10;
        switch (type) {
          case 'f32':
            return [name, base + 1];
          case 'vec2f':
            return [name, [base + 1, base + 2]];
          case 'vec3f':
            return [name, [base + 1, base + 2, base + 3]];
          default:
            return [
              name,
              [
                [1, 2, 3],
                [4, 5, 6],
                [7, 8, 9],
              ],
            ];
        }
      }),
    ) as unknown as FrameFieldValues;
    const buffer = new ArrayBuffer(FRAME_SIZE);
    writeFrameUniforms(buffer, values);
    const floats = new Float32Array(buffer);
    expect(floats[FRAME_FIELDS.shininess.offset / 4]).toBe(values.shininess);
    expect(floats[FRAME_FIELDS.minorRadius.offset / 4]).toBe(values.minorRadius);
    expect(Array.from(floats.subarray(FRAME_FIELDS.cameraUp.offset / 4, FRAME_FIELDS.cameraUp.offset / 4 + 3))).toEqual(
      [...values.cameraUp],
    );
    const m = FRAME_FIELDS.worldFromObject.offset / 4;
    expect(Array.from(floats.subarray(m, m + 12))).toEqual([1, 4, 7, 0, 2, 5, 8, 0, 3, 6, 9, 0]);
  });
});

describe('enumerations shared with WGSL', () => {
  it('VIEW_* constants follow the order of VIEWS', () => {
    const constants = wgslConstants(picture, 'VIEW_');
    expect([...constants.entries()]).toEqual(VIEWS.map((view, index) => [`VIEW_${view.toUpperCase()}`, index]));
  });

  it('RESHADE_TILE is the same tile side in the reshade pass and in the size of its tile texture', () => {
    expect([...wgslConstants(reshade, 'RESHADE_TILE').entries()]).toEqual([['RESHADE_TILE', RESHADE_TILE]]);
  });

  it('sets exactly the override constants that the picture shader declares', () => {
    const declared = [...assembleShader(RENDER_SHADER_PARTS).overrides].sort();
    const variant = shaderVariant({ ...DEFAULT_STATE, aa: true });
    expect(Object.keys(overrideConstants(variant)).sort()).toEqual(declared);
  });
});
