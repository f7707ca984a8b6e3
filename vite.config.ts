import { defineConfig, type Plugin } from 'vite';

// The production page allows only its own scripts: no inline script, no eval.
const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self'",
  "style-src 'self'",
  "img-src 'self' blob: data:",
  "connect-src 'self'",
  "object-src 'none'",
  "base-uri 'self'",
  "form-action 'none'",
].join('; ');

function contentSecurityPolicy(): Plugin {
  return {
    name: 'content-security-policy',
    apply: 'build',
    transformIndexHtml: () => [
      {
        tag: 'meta',
        attrs: { 'http-equiv': 'Content-Security-Policy', content: CONTENT_SECURITY_POLICY },
        injectTo: 'head-prepend',
      },
    ],
  };
}

export default defineConfig({
  // Relative base: the build works from any static host and sub-path.
  base: './',
  plugins: [contentSecurityPolicy()],
  build: {
    target: 'es2022',
    // Textures stay files fetched at run time, like any user image.
    assetsInlineLimit: 0,
    // Every browser with WebGPU supports module preloading.
    modulePreload: { polyfill: false },
    // Licence headers (/*! ... */) stay: mediabunny's MPL-2.0 notice travels with its code.
    rolldownOptions: { output: { comments: { legal: true } } },
  },
});
