// The study controls' entry, loaded through src/app/feature-registry.ts once the first frame is
// drawn: typed slider values, the field of view, camera presets, the pose at time 0, the time
// scrubber and fullscreen (study-controls.ts).

export { bindStudyControls, type StudyApp, type StudyElements } from './study-controls';
