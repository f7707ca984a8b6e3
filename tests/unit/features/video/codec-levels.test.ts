// Codec levels and encoder configurations: the lowest level whose limits hold the picture size,
// sample rate and bitrate, against hand-checked cases from each codec's level table, and the codec
// strings and bitrates each format asks the encoder for.

import { describe, expect, it } from 'vitest';
import { AV1_LEVELS, AVC_LEVELS, VP9_LEVELS, levelFor } from '../../../../src/features/video/codec-levels';
import {
  VIDEO_FORMATS,
  encoderConfig,
  videoBitrate,
  type VideoFormatName,
} from '../../../../src/features/video/codecs';

const format = (name: VideoFormatName) => VIDEO_FORMATS.find((f) => f.name === name)!;

describe('levelFor', () => {
  it('picks the lowest level that holds the picture, as the level tables do', () => {
    expect(levelFor(AVC_LEVELS, 1920, 1080, 30, 8e6, 16)?.code).toBe('28'); // 4.0: 8160 macroblocks
    expect(levelFor(AVC_LEVELS, 1920, 1080, 60, 8e6, 16)?.code).toBe('2a'); // 4.2: 489 600 macroblocks/s
    expect(levelFor(AVC_LEVELS, 1280, 720, 30, 4e6, 16)?.code).toBe('1f'); // 3.1
    expect(levelFor(AVC_LEVELS, 3840, 2160, 30, 20e6, 16)?.code).toBe('33'); // 5.1
    expect(levelFor(VP9_LEVELS, 1920, 1080, 30, 8e6)?.code).toBe('40');
    expect(levelFor(VP9_LEVELS, 3840, 2160, 60, 40e6)?.code).toBe('51');
    expect(levelFor(AV1_LEVELS, 1920, 1080, 30, 8e6)?.code).toBe('08'); // 4.0
    expect(levelFor(AV1_LEVELS, 640, 360, 30, 1e6)?.code).toBe('01'); // 2.1
  });

  it('goes up a level for the bitrate alone, and for a long thin picture', () => {
    expect(levelFor(VP9_LEVELS, 96, 96, 12, 150e3)?.code).toBe('10');
    expect(levelFor(VP9_LEVELS, 96, 96, 12, 250e3)?.code).toBe('11');
    // 4096 × 16 is few samples but wider than √(8 · 36 864) = 543 allows at level 1.
    expect(levelFor(VP9_LEVELS, 4096, 16, 12, 150e3)?.code).toBe('40');
  });

  it('finds none beyond the last level', () => {
    expect(levelFor(AVC_LEVELS, 16384, 16384, 30, 1e6, 16)).toBeNull();
    expect(levelFor(AV1_LEVELS, 1920, 1080, 30, 1e9)).toBeNull();
  });

  it('lists each table in rising order of every limit', () => {
    for (const table of [VP9_LEVELS, AV1_LEVELS, AVC_LEVELS]) {
      for (let i = 1; i < table.length; i++) {
        const [a, b] = [table[i - 1]!, table[i]!];
        expect(b.maxPictureSamples).toBeGreaterThanOrEqual(a.maxPictureSamples);
        expect(b.maxSampleRate).toBeGreaterThanOrEqual(a.maxSampleRate);
        expect(b.maxBitrate).toBeGreaterThanOrEqual(a.maxBitrate);
      }
    }
  });
});

describe('encoderConfig', () => {
  const request = { width: 1280, height: 720, fps: 30, quality: 'high', format: 'auto' } as const;

  it('writes the codec string of each format with its level', () => {
    expect(encoderConfig(format('webm-vp9'), request)?.codec).toBe('vp09.00.31.08');
    expect(encoderConfig(format('webm-av1'), request)?.codec).toBe('av01.0.05M.08');
    // H.264 3.1: 3600 macroblocks, 108 000 a second, exactly 720p at 30 fps.
    expect(encoderConfig(format('mp4-avc'), request)).toMatchObject({ codec: 'avc1.64001f', avc: { format: 'avc' } });
  });

  it('asks for more bits at higher quality and from the less efficient codec, never under the floor', () => {
    const vp9 = format('webm-vp9');
    const rates = (['low', 'medium', 'high', 'best'] as const).map((q) => videoBitrate(vp9, q, 1920, 1080, 30));
    expect(rates).toEqual([...rates].sort((a, b) => a - b));
    expect(rates[2]).toBe(Math.round(0.15 * 1920 * 1080 * 30));
    expect(videoBitrate(format('mp4-avc'), 'high', 1920, 1080, 30)).toBeGreaterThan(rates[2]!);
    expect(videoBitrate(format('webm-av1'), 'high', 1920, 1080, 30)).toBeLessThan(rates[2]!);
    expect(videoBitrate(vp9, 'low', 96, 96, 12)).toBe(250e3);
  });
});
