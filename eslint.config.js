// Lint rules of the project: typescript-eslint's type-aware recommended set, plus the rules that
// keep the layers honest (math → scene → gpu → app → ui → main: no import runs up), the features
// apart (src/features/<name>/: no feature imports another; the core loads one only through
// src/app/feature-registry.ts's dynamic import() of its entry, and may name the entry's types), and
// what ships apart from what only tests use (src/ never imports tests/, scripts/ or tools/).

import { readdirSync } from 'node:fs';
import js from '@eslint/js';
import globals from 'globals';
import tseslint from 'typescript-eslint';

/** Folders of src/ in layer order: a file may import from its own layer and those before it. */
const LAYERS = ['math', 'scene', 'gpu', 'app', 'ui'];

/** The feature folders of src/features/. */
const FEATURES = readdirSync(new URL('./src/features/', import.meta.url), { withFileTypes: true })
  .filter((entry) => entry.isDirectory())
  .map((entry) => entry.name);

const SHIPS_ALONE = {
  group: ['**/tests/*', '**/scripts/*', '**/tools/*'],
  message: 'What ships never imports test, script or tool code.',
};

/** What the core may take from a feature: the types of its entry, nothing else. */
const FEATURE_ENTRY_TYPES_ONLY = [
  {
    regex: '(^|/)features/[^/]+/(?!index$)',
    message: 'The core reaches a feature only through its entry (features/<name>/index.ts).',
  },
  {
    regex: '(^|/)features/[^/]+/index$',
    allowTypeImports: true,
    message: "The core loads a feature's code only through src/app/feature-registry.ts (a dynamic import()).",
  },
];

/** Restricted-import options that forbid the layers above `layer`, features, tests and scripts. */
function importsAbove(layer) {
  const above = LAYERS.slice(LAYERS.indexOf(layer) + 1);
  return {
    patterns: [
      ...above.map((name) => ({
        group: [`../${name}/*`, `../../src/${name}/*`],
        message: `src/${layer} sits below src/${name} in the layers (math → scene → gpu → app → ui): move the shared piece down.`,
      })),
      ...FEATURE_ENTRY_TYPES_ONLY,
      SHIPS_ALONE,
    ],
  };
}

/** A dynamic import() of a feature anywhere in the core but the registry. */
const FEATURE_LOADS = {
  selector: 'ImportExpression[source.value=/(^|\\/)features\\//]',
  message: "Load a feature through src/app/feature-registry.ts, the one place that names a feature's entry.",
};

export default tseslint.config(
  { ignores: ['dist/', 'node_modules/', 'tests/output/'] },
  js.configs.recommended,
  ...tseslint.configs.recommendedTypeChecked,
  {
    languageOptions: {
      parserOptions: { projectService: true, tsconfigRootDir: import.meta.dirname },
      globals: { ...globals.browser, ...globals.node },
    },
    rules: {
      'no-shadow': 'off',
      '@typescript-eslint/no-shadow': 'error',
      '@typescript-eslint/no-floating-promises': 'error',
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
      eqeqeq: ['error', 'always'],
      'no-console': 'off',
    },
  },
  ...LAYERS.map((layer) => ({
    files: [`src/${layer}/**/*.ts`],
    rules: {
      '@typescript-eslint/no-restricted-imports': ['error', importsAbove(layer)],
      'no-restricted-syntax': ['error', FEATURE_LOADS],
    },
  })),
  {
    files: ['src/main.ts'],
    rules: {
      '@typescript-eslint/no-restricted-imports': ['error', { patterns: [...FEATURE_ENTRY_TYPES_ONLY, SHIPS_ALONE] }],
      'no-restricted-syntax': ['error', FEATURE_LOADS],
    },
  },
  { files: ['src/app/feature-registry.ts'], rules: { 'no-restricted-syntax': 'off' } },
  ...FEATURES.map((feature) => ({
    files: [`src/features/${feature}/**/*.ts`],
    rules: {
      '@typescript-eslint/no-restricted-imports': [
        'error',
        {
          patterns: [
            {
              regex: `^\\.\\./(?!\\.\\./)|(^|/)features/(?!${feature}/)`,
              message: `src/features/${feature} may use the core and its own folder, never another feature.`,
            },
            SHIPS_ALONE,
          ],
        },
      ],
    },
  })),
  {
    files: ['**/*.js', '**/*.mjs'],
    ...tseslint.configs.disableTypeChecked,
  },
);
