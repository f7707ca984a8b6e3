// The video size field: W×H with even sides, within the GPU's limit, and a message for anything
// else with the nearest size that can be used.

import { describe, expect, it } from 'vitest';
import { checkVideoSize, parseVideoSize } from '../../../../src/features/video/size';

describe('parseVideoSize', () => {
  it('reads W×H written in the usual ways', () => {
    for (const text of ['640x360', ' 640 x 360 ', '640×360', '640X360', '640*360']) {
      expect(parseVideoSize(text, 8192)).toEqual({ ok: true, width: 640, height: 360 });
    }
    expect(parseVideoSize('8192x16', 8192)).toEqual({ ok: true, width: 8192, height: 16 });
  });

  it('explains odd, oversized, undersized and unreadable sizes', () => {
    const reason = (text: string, max = 4096) => {
      const size = parseVideoSize(text, max);
      return size.ok ? null : size.reason;
    };
    expect(reason('97x97')).toBe(
      '97 × 97 has an odd side; video needs even sides (colour is stored at half resolution).',
    );
    expect(reason('4098x64')).toBe('4098 × 64 is larger than this GPU renders: at most 4096 pixels a side.');
    expect(reason('8x8')).toMatch(/too small: a video needs at least 16 pixels a side/);
    expect(reason('big')).toBe('"big" is not a video size: type width×height, e.g. 640x360.');
    expect(reason('')).toMatch(/is not a video size/);
    expect(reason('1e3x500')).toMatch(/is not a video size/);
    expect(reason('-640x360')).toMatch(/is not a video size/);
  });

  it('suggests the nearest size that can be used, the same shape when too large', () => {
    const suggestion = (text: string, max = 8192) => {
      const size = parseVideoSize(text, max);
      return size.ok ? null : size.suggestion;
    };
    expect(suggestion('321x181')).toBe('320x180');
    expect(suggestion('640x17')).toBe('640x16');
    expect(suggestion('0x0')).toBe('16x16');
    expect(suggestion('99999x99999')).toBe('8192x8192');
    expect(suggestion('20000x10000')).toBe('8192x4096');
    expect(suggestion('4097x64', 4097)).toBe('4096x64');
    expect(suggestion('abc')).toBeNull();
    for (const text of ['321x181', '0x0', '99999x99999', '20000x10000', '9x99999']) {
      expect(parseVideoSize(suggestion(text)!, 8192).ok, text).toBe(true);
    }
  });

  it('writes a valid size the one way', () => {
    expect(checkVideoSize(' 640 × 360 ', 8192)).toEqual({
      ok: true,
      value: { width: 640, height: 360 },
      text: '640x360',
    });
  });
});
