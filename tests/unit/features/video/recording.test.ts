// What one press of Save video reports, as typed events with the recorder stubbed: progress with
// the share of frames done, then one outcome (saved, cancelled or failed), each shown as the notice
// kind the page gives it.

import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { VIDEO_FORMATS } from '../../../../src/features/video/codecs';
import { VIDEO_NOTICE_KINDS, type VideoEvent } from '../../../../src/features/video/events';
import { VideoCancelled, recordTurn } from '../../../../src/features/video/export';
import { recordVideo } from '../../../../src/features/video/recording';
import type { TurnFrames } from '../../../../src/features/video/turn-frames';

vi.mock('../../../../src/features/video/export', async (original) => ({
  ...(await original<typeof import('../../../../src/features/video/export')>()),
  recordTurn: vi.fn(),
}));
const recorder = vi.mocked(recordTurn);

const frames: TurnFrames = { fps: 12, turnSeconds: 0.25, count: 3, openMotions: [] };
const app = { maxImageSize: 4096, imageSeries: () => ({ renderAt: vi.fn(), close: vi.fn() }) };
const choices = { size: '96x96', quality: 'high', format: 'auto' };
const clicked: string[] = [];

/** The events of one recording as chosen, with the recorder stubbed by `run`. */
async function eventsOf(run: typeof recordTurn, size = choices.size): Promise<VideoEvent[]> {
  recorder.mockImplementation(run);
  const events: VideoEvent[] = [];
  await recordVideo(app, frames, { ...choices, size }, (event) => events.push(event), new AbortController().signal);
  return events;
}

beforeEach(() => {
  clicked.length = 0;
  const link = { href: '', download: '', click: () => clicked.push(link.download) };
  vi.stubGlobal('document', { createElement: () => link });
  vi.stubGlobal('URL', { createObjectURL: () => 'blob:video', revokeObjectURL: () => undefined });
});
afterEach(() => {
  vi.unstubAllGlobals();
  recorder.mockReset();
});

describe('recordVideo', () => {
  it('reports each frame as progress, then the saved file, and downloads it', async () => {
    const events = await eventsOf((_app, _request, turn, onFrame) => {
      for (let done = 1; done <= turn.count; done++) onFrame(done);
      const file = new Blob([new Uint8Array(3000)]);
      return Promise.resolve({ file, fileName: 'torus.webm', format: VIDEO_FORMATS[0]!, frames: turn.count });
    });
    expect(events.slice(0, 3)).toEqual(
      [1, 2, 3].map((done) => ({
        kind: 'progress',
        message: `Recording frame ${done} of 3…`,
        done: done / 3,
      })),
    );
    expect(events).toHaveLength(4);
    expect(events[3]!.kind).toBe('saved');
    expect(events[3]!.message).toMatch(/^Saved torus\.webm: VP9 \(WebM\), 3 frames, 3 KB, in [\d.]+ s\.$/);
    expect(clicked).toEqual(['torus.webm']);
  });

  it('reports a cancelled recording as cancelled, and a failed one with its reason, saving nothing', async () => {
    expect(await eventsOf(() => Promise.reject(new VideoCancelled()))).toEqual([
      { kind: 'cancelled', message: 'Video cancelled; nothing was saved.' },
    ]);
    expect(await eventsOf(() => Promise.reject(new Error('no codec')))).toEqual([
      { kind: 'failed', message: 'The video could not be made: no codec' },
    ]);
    expect(clicked).toEqual([]);
  });

  it('reports a size it cannot use as failed, without recording', async () => {
    const [event, ...rest] = await eventsOf(() => Promise.reject(new Error('recorded')), '97x96');
    expect([event!.kind, rest]).toEqual(['failed', []]);
    expect(event!.message).toMatch(/^97 × 96 has an odd side/);
    expect(recorder).not.toHaveBeenCalled();
  });
});

describe('VIDEO_NOTICE_KINDS', () => {
  it('keeps progress in place until the outcome: news when saved or cancelled, an error when failed', () => {
    expect(VIDEO_NOTICE_KINDS).toEqual({ progress: 'progress', saved: 'news', cancelled: 'news', failed: 'error' });
  });
});
