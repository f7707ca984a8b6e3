// Scores a `normal`-view picture against the float64 reference: false hits, false misses and
// normals more than 2° off, leaving out only the reference's ambiguous pixels; and a shaded
// picture's coverage (a hit is any pixel that is not the background's colour).

import type { ReferenceImage } from '../../oracles/reference-tracer';
import { angleDegrees, type Vec3 } from '../../../src/math/vec3';
import type { Image } from './images';

export const MAX_NORMAL_ERROR_DEGREES = 2;

export interface Score {
  readonly pixels: number;
  readonly hits: number;
  readonly ambiguous: number;
  readonly falseHits: number;
  readonly falseMisses: number;
  readonly normalsOff: number;
  readonly maxNormalError: number;
}

export const wrong = (s: Score): number => s.falseHits + s.falseMisses + s.normalsOff;

/** The score, and a picture of the mistakes: red false hits, blue false misses, yellow normals. */
export function scoreNormals(image: Image, reference: ReferenceImage): { score: Score; marks: Image } {
  if (image.width !== reference.width || image.height !== reference.height) {
    throw new Error(`picture ${image.width}×${image.height} vs reference ${reference.width}×${reference.height}`);
  }
  const marks = new Uint8Array(image.data.length);
  let hits = 0;
  let ambiguous = 0;
  let falseHits = 0;
  let falseMisses = 0;
  let normalsOff = 0;
  let maxNormalError = 0;
  for (let k = 0; k < reference.hit.length; k++) {
    const [r = 0, g = 0, b = 0] = image.data.subarray(k * 4, k * 4 + 3);
    const shownHit = r + g + b > 0;
    const grey = shownHit ? 70 : 20;
    let mark: [number, number, number] = [grey, grey, grey];
    if (reference.ambiguous[k]) {
      ambiguous++;
      mark = [0, 90, 0];
    } else if (reference.hit[k] && !shownHit) {
      falseMisses++;
      mark = [40, 90, 255];
    } else if (!reference.hit[k] && shownHit) {
      falseHits++;
      mark = [255, 40, 40];
    } else if (reference.hit[k]) {
      hits++;
      const shown: Vec3 = [(2 * r) / 255 - 1, (2 * g) / 255 - 1, (2 * b) / 255 - 1];
      const expected: Vec3 = [
        reference.normal[k * 3] ?? 0,
        reference.normal[k * 3 + 1] ?? 0,
        reference.normal[k * 3 + 2] ?? 0,
      ];
      const error = angleDegrees(shown, expected);
      maxNormalError = Math.max(maxNormalError, error);
      if (error > MAX_NORMAL_ERROR_DEGREES) {
        normalsOff++;
        mark = [255, 220, 0];
      }
    }
    marks.set([...mark, 255], k * 4);
  }
  return {
    score: { pixels: reference.hit.length, hits, ambiguous, falseHits, falseMisses, normalsOff, maxNormalError },
    marks: { width: image.width, height: image.height, data: marks },
  };
}

/** False hits and misses of a shaded picture drawn without anti-aliasing, whose misses are `background`. */
export function scoreCoverage(
  image: Image,
  reference: ReferenceImage,
  background: readonly [number, number, number],
): { falseHits: number; falseMisses: number } {
  let falseHits = 0;
  let falseMisses = 0;
  for (let k = 0; k < reference.hit.length; k++) {
    if (reference.ambiguous[k]) continue;
    const shownHit = [0, 1, 2].some((c) => image.data[k * 4 + c] !== background[c]);
    if (reference.hit[k] && !shownHit) falseMisses++;
    if (!reference.hit[k] && shownHit) falseHits++;
  }
  return { falseHits, falseMisses };
}
