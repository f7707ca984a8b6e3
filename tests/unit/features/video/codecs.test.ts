// The codec choice: "auto" takes the first format mediabunny says this browser encodes, in order;
// a chosen format is asked alone; each is asked at the video's size, rate and its own bitrate, and
// mediabunny writes the codec string (with its level) that the browser is asked about. Without
// WebCodecs, or with no codec, the reason names the formats tried.

import { afterEach, describe, expect, it, vi } from 'vitest';
import * as mediabunny from 'mediabunny';
import { VIDEO_FORMATS, chooseCodec, videoBitrate, type VideoRequest } from '../../../../src/features/video/codecs';

vi.mock('mediabunny', async (original) => {
  const actual = await original<typeof mediabunny>();
  return { ...actual, canEncodeVideo: vi.fn(actual.canEncodeVideo) };
});
const canEncodeVideo = vi.mocked(mediabunny.canEncodeVideo);

const request = (format: VideoRequest['format'], width = 96): VideoRequest => ({
  width,
  height: 96,
  fps: 12,
  quality: 'high',
  format,
});

/** A browser whose encoder takes the codecs in `codecs` (by their prefix, e.g. "vp09"); the configs it was asked. */
function encoderTaking(...codecs: string[]): VideoEncoderConfig[] {
  const asked: VideoEncoderConfig[] = [];
  vi.stubGlobal('VideoEncoder', {
    isConfigSupported: (config: VideoEncoderConfig) => {
      asked.push(config);
      return Promise.resolve({ supported: codecs.some((c) => config.codec.startsWith(c)), config });
    },
  });
  return asked;
}

afterEach(() => {
  vi.unstubAllGlobals();
  canEncodeVideo.mockReset();
});

describe('chooseCodec', () => {
  it('takes the first format of "auto" that mediabunny can encode, asked in order', async () => {
    encoderTaking();
    canEncodeVideo.mockImplementation((codec) => Promise.resolve(codec !== 'vp9'));
    const choice = await chooseCodec(request('auto'));
    expect(choice.ok && choice.format.name).toBe('webm-av1');
    expect(canEncodeVideo.mock.calls.map(([codec]) => codec)).toEqual(['vp9', 'av1']);
    expect(canEncodeVideo.mock.calls[0]![1]).toMatchObject({ width: 96, height: 96, frameRate: 12 });
  });

  it('asks only for the chosen format, and says so when it cannot be encoded', async () => {
    encoderTaking();
    canEncodeVideo.mockResolvedValue(false);
    expect(await chooseCodec(request('mp4-avc'))).toEqual({
      ok: false,
      reason: 'This browser cannot encode H.264 (MP4) at 96 × 96 at 12 fps: choose another format or size.',
    });
    expect(canEncodeVideo.mock.calls.map(([codec]) => codec)).toEqual(['avc']);
  });

  it('names every format when "auto" finds none', async () => {
    encoderTaking();
    canEncodeVideo.mockResolvedValue(false);
    const choice = await chooseCodec(request('auto'));
    expect(!choice.ok && choice.reason).toBe(
      'This browser encodes none of VP9 (WebM), AV1 (WebM), H.264 (MP4) at 96 × 96 at 12 fps, so it cannot save this video.',
    );
  });

  it('says there is no encoder where the browser has no WebCodecs, asking nothing', async () => {
    vi.stubGlobal('VideoEncoder', undefined);
    const choice = await chooseCodec(request('auto'));
    expect(!choice.ok && choice.reason).toMatch(/^This browser has no WebCodecs video encoder/);
    expect(canEncodeVideo).not.toHaveBeenCalled();
  });

  it("asks the browser with mediabunny's codec string and level, at the format's own bitrate", async () => {
    // A width of its own, since mediabunny remembers each configuration's answer.
    const asked = encoderTaking('av01');
    const choice = await chooseCodec(request('auto', 98));
    expect(choice.ok && choice.format.name).toBe('webm-av1');
    expect(asked.map((config) => config.codec.slice(0, 4))).toEqual(['vp09', 'av01']);
    const [vp9, av1] = VIDEO_FORMATS;
    expect(asked[0]).toMatchObject({ width: 98, height: 96, framerate: 12, bitrateMode: 'variable' });
    expect(asked[0]!.codec).toMatch(/^vp09\.00\.\d\d\.08/);
    expect(asked.map((config) => config.bitrate)).toEqual([
      videoBitrate(vp9!, 'high', 98, 96, 12),
      videoBitrate(av1!, 'high', 98, 96, 12),
    ]);
  });
});

describe('videoBitrate', () => {
  it('gives each quality its bits per pixel, scaled for the codec, never under 250 kbit/s', () => {
    const [vp9, av1, avc] = VIDEO_FORMATS;
    expect(videoBitrate(vp9!, 'high', 1920, 1080, 30)).toBe(9_331_200);
    expect(videoBitrate(av1!, 'best', 1280, 720, 30)).toBe(6_220_800);
    expect(videoBitrate(avc!, 'low', 1280, 720, 60)).toBe(3_317_760);
    expect(videoBitrate(vp9!, 'low', 96, 96, 12)).toBe(250_000);
  });
});
