// CPU side of the WGSL `Frame` struct (shaders/bindings.wgsl): one offset table and one writer.
// A unit test parses the WGSL struct and holds this table to it.

import type { Mat3 } from '../math/rotation';
import type { Vec3 } from '../math/vec3';

type FieldType = 'f32' | 'vec2f' | 'vec3f' | 'mat3x3f';

export const FRAME_FIELDS = {
  cameraRight: { offset: 0, type: 'vec3f' },
  tanHalfFovX: { offset: 12, type: 'f32' },
  cameraUp: { offset: 16, type: 'vec3f' },
  tanHalfFovY: { offset: 28, type: 'f32' },
  cameraForward: { offset: 32, type: 'vec3f' },
  minorRadius: { offset: 44, type: 'f32' },
  centreInCamera: { offset: 48, type: 'vec3f' },
  majorRadius: { offset: 60, type: 'f32' },
  eyeInObject: { offset: 64, type: 'vec3f' },
  ambient: { offset: 76, type: 'f32' },
  lightInObject: { offset: 80, type: 'vec3f' },
  shininess: { offset: 92, type: 'f32' },
  albedo: { offset: 96, type: 'vec3f' },
  worldFromObject: { offset: 112, type: 'mat3x3f' },
  textureRepeat: { offset: 160, type: 'vec2f' },
  viewportSize: { offset: 168, type: 'vec2f' },
  background: { offset: 176, type: 'vec3f' },
  pixelOrigin: { offset: 192, type: 'vec2f' },
  targetSize: { offset: 200, type: 'vec2f' },
  cutNormal: { offset: 208, type: 'vec3f' },
  compareSplit: { offset: 220, type: 'f32' },
} as const satisfies Record<string, { offset: number; type: FieldType }>;

export const FRAME_SIZE = 224;

export type FrameFieldName = keyof typeof FRAME_FIELDS;

/** The value each field of the layout takes: what FrameValues (frame-values.ts) must supply. */
type ValueOf<T extends FieldType> = T extends 'f32'
  ? number
  : T extends 'vec2f'
    ? readonly [number, number]
    : T extends 'vec3f'
      ? Vec3
      : Mat3;

/** The values of the layout's fields, by name. */
export type FrameFieldValues = { readonly [K in FrameFieldName]: ValueOf<(typeof FRAME_FIELDS)[K]['type']> };

/** Writes `values` into `target` (FRAME_SIZE bytes). Matrices go in as WGSL columns. */
export function writeFrameUniforms(target: ArrayBuffer, values: FrameFieldValues): void {
  const floats = new Float32Array(target);
  for (const name of Object.keys(FRAME_FIELDS) as FrameFieldName[]) {
    const { offset, type } = FRAME_FIELDS[name];
    const at = offset / 4;
    const value = values[name];
    switch (type) {
      case 'f32':
        floats[at] = value as number;
        break;
      case 'vec2f':
      case 'vec3f':
        floats.set(value as readonly number[], at);
        break;
      case 'mat3x3f': {
        const [row0, row1, row2] = value as Mat3;
        for (const column of [0, 1, 2] as const) {
          floats.set([row0[column], row1[column], row2[column]], at + column * 4);
        }
        break;
      }
    }
  }
}
