// The embed feature's entry, loaded through src/app/feature-registry.ts: the overlay of an
// embedded picture (embed=1), loaded at start only there, and Share's Copy embed code, loaded on
// its first click.

export { copyEmbedCode } from './copy-code';
export { embedCode, embedLink, openLink } from './embed-code';
export { showEmbedOverlay, type EmbeddedApp } from './overlay';
