// Lint rules of the project: typescript-eslint's type-aware recommended set, plus the rules that
// keep the layers honest (math → scene → gpu → app → ui → main: no import runs up) and what ships
// apart from what only tests use (src/ never imports tests/, scripts/ or tools/).

import js from '@eslint/js';
import globals from 'globals';
import tseslint from 'typescript-eslint';

/** Folders of src/ in layer order: a file may import from its own layer and those before it. */
const LAYERS = ['math', 'scene', 'gpu', 'app', 'ui'];

/** no-restricted-imports patterns that forbid the layers above `layer`, tests and scripts. */
function importsAbove(layer) {
  const above = LAYERS.slice(LAYERS.indexOf(layer) + 1);
  return {
    patterns: [
      ...above.map((name) => ({
        group: [`../${name}/*`, `../../src/${name}/*`],
        message: `src/${layer} sits below src/${name} in the layers (math → scene → gpu → app → ui): move the shared piece down.`,
      })),
      {
        group: ['**/tests/*', '**/scripts/*', '**/tools/*'],
        message: 'What ships never imports test, script or tool code.',
      },
    ],
  };
}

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
    rules: { 'no-restricted-imports': ['error', importsAbove(layer)] },
  })),
  {
    files: ['src/main.ts'],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            {
              group: ['**/tests/*', '**/scripts/*', '**/tools/*'],
              message: 'What ships never imports test, script or tool code.',
            },
          ],
        },
      ],
    },
  },
  {
    files: ['**/*.js', '**/*.mjs'],
    ...tseslint.configs.disableTypeChecked,
  },
);
