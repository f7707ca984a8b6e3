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

/**
 * WGSL ships without its comments, which are a third of its text: each comment is cut to the end
 * of its line and every line is kept, so the compiler's line numbers still name the file's own
 * lines (shaders/ has no block comments and WGSL no string literals).
 */
function wgslWithoutComments(): Plugin {
  return {
    name: 'wgsl-without-comments',
    apply: 'build',
    transform(code, id) {
      if (!/\.wgsl\?raw$/.test(id)) return null;
      const match = /^export default (".*");?\s*$/s.exec(code);
      if (!match?.[1]) return null;
      const text = JSON.parse(match[1]) as string;
      const stripped = text
        .split('\n')
        .map((line) => line.replace(/\s*\/\/.*$/, ''))
        .join('\n');
      return { code: `export default ${JSON.stringify(stripped)};`, map: null };
    },
  };
}

export default defineConfig({
  // Relative base: the build works from any static host and sub-path.
  base: './',
  plugins: [contentSecurityPolicy(), wgslWithoutComments()],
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
