// What the recorder tells the page while a video is made and when it ends, as typed events: the
// page shows them in the notice area without reading the words. Progress carries the share done.

import type { NoticeKind } from '../../ui/notices';

export type VideoEvent =
  | { readonly kind: 'progress'; readonly message: string; readonly done: number }
  | { readonly kind: 'saved' | 'cancelled' | 'failed'; readonly message: string };

export type VideoListener = (event: VideoEvent) => void;

/** How the notice area shows each: progress until the outcome, which is news or an error. */
export const VIDEO_NOTICE_KINDS: Record<VideoEvent['kind'], NoticeKind> = {
  progress: 'progress',
  saved: 'news',
  cancelled: 'news',
  failed: 'error',
};

/** The outcome of an error: what failed, and the error's own words. */
export function failed(what: string, error: unknown): VideoEvent {
  return { kind: 'failed', message: `${what}: ${error instanceof Error ? error.message : String(error)}` };
}
