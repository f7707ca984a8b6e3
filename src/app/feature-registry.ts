// The features that cut across the layers (src/features/<name>/), each loaded on first use through
// its entry: the one place where the core loads a feature's code (lint holds every other file to
// type imports). A failed load rejects; the caller reports it and the app goes on.

export const loadInspector = () => import('../features/inspector/index');
export const loadVideo = () => import('../features/video/index');
export const loadEmbed = () => import('../features/embed/index');
export const loadDiagnostics = () => import('../features/diagnostics/index');
export const loadStudyControls = () => import('../features/study-controls/index');
export const loadCompare = () => import('../features/compare/index');
