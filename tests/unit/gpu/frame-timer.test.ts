// Where a timed frame's passes write their timestamps: the first pass at its start, the last at
// its end, a pass in between and an untimed frame nowhere.

import { describe, expect, it } from 'vitest';
import { passTimestamps, type FrameTimestamps } from '../../../src/gpu/frame-timer';

const timestamps = { querySet: {} as GPUQuerySet, beginIndex: 0, endIndex: 1 } satisfies FrameTimestamps;

describe('passTimestamps', () => {
  it('writes both ends for a frame of one pass', () => {
    expect(passTimestamps(timestamps)).toEqual({
      timestampWrites: { querySet: timestamps.querySet, beginningOfPassWriteIndex: 0, endOfPassWriteIndex: 1 },
    });
  });

  it('writes only the start of the first pass and the end of the last', () => {
    expect(passTimestamps(timestamps, { first: true })).toEqual({
      timestampWrites: { querySet: timestamps.querySet, beginningOfPassWriteIndex: 0 },
    });
    expect(passTimestamps(timestamps, { last: true })).toEqual({
      timestampWrites: { querySet: timestamps.querySet, endOfPassWriteIndex: 1 },
    });
  });

  it('writes nothing for a pass in between or an untimed frame', () => {
    expect(passTimestamps(timestamps, { first: false, last: false })).toEqual({});
    expect(passTimestamps(undefined)).toEqual({});
  });
});
