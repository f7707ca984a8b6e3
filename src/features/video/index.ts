// The video feature's entry, loaded through src/app/feature-registry.ts once the first frame is
// drawn: the Save video controls and how their events show as notices; the recorder itself
// (recording.ts, the muxer) loads on the first save.

export { bindVideoControls } from './controls';
export { VIDEO_NOTICE_KINDS, type VideoEvent } from './events';
