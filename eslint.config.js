// @ts-check
import js from '@eslint/js';
import globals from 'globals';
import tseslint from 'typescript-eslint';

/** The math index re-exports every module; importing it ties them all to every page's chunk. */
const MATH_INDEX = {
  regex: '^(\\.\\./)+math$',
  message: 'Import the module itself (../math/quat), so a page loads only what it uses.',
};

export default tseslint.config(
  {
    ignores: [
      'dist/',
      'dist-test/',
      'node_modules/',
      'test-results/',
      'playwright-report/',
      'bench/results/',
    ],
  },
  js.configs.recommended,
  ...tseslint.configs.strict,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      '@typescript-eslint/consistent-type-imports': 'error',
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_' }],
    },
  },
  {
    // Nothing typed, pasted, dropped, linked or logged may reach the page as HTML: the site builds
    // its DOM with h()/textContent only, and these sinks are refused outright.
    files: ['src/**/*.ts'],
    rules: {
      'no-restricted-properties': [
        'error',
        ...['innerHTML', 'outerHTML', 'insertAdjacentHTML', 'createContextualFragment'].map(
          (property) => ({ property, message: 'Build DOM with h() and textContent.' }),
        ),
      ],
      'no-restricted-syntax': [
        'error',
        {
          selector: "MemberExpression[property.name='write'][object.name='document']",
          message: 'Build DOM with h() and textContent.',
        },
        {
          selector: "NewExpression[callee.name='DOMParser']",
          message: 'Build DOM with h() and textContent.',
        },
      ],
    },
  },
  {
    // The service worker's template runs in a ServiceWorkerGlobalScope, not in a page.
    files: ['vite-plugins/service-worker.js'],
    languageOptions: { globals: { ...globals.serviceworker } },
  },
  {
    // Tests index fixed-size arrays they just built; `!` there says what the types cannot.
    files: ['tests/**/*.ts'],
    rules: { '@typescript-eslint/no-non-null-assertion': 'off' },
  },
  // The layers import only downward: math ← gl ← ui ← slides ← playground and the embed element.
  ...[
    ['src/math/**/*.ts', ['gl', 'ui', 'slides', 'playground', 'embed']],
    ['src/gl/**/*.ts', ['ui', 'slides', 'playground', 'embed']],
    ['src/ui/**/*.ts', ['slides', 'playground', 'embed']],
    ['src/slides/**/*.ts', ['playground', 'embed']],
    ['src/{playground,embed}/**/*.ts', []],
  ].map(([files, above]) => ({
    files: [files],
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            MATH_INDEX,
            ...(above.length === 0
              ? []
              : [
                  {
                    regex: `^(\\.\\.?/)+(${above.join('|')})/`,
                    message: `A layer imports only from the layers below it (math ← gl ← ui ← slides); this reaches up into ${above.join(', ')}.`,
                  },
                ]),
          ],
        },
      ],
    },
  })),
  {
    // The rotation math must not reach the page or WebGL: no DOM globals there.
    files: ['src/math/**/*.ts'],
    languageOptions: { globals: { ...globals.es2022 } },
    rules: {
      'no-restricted-globals': [
        'error',
        'window',
        'document',
        'navigator',
        'WebGL2RenderingContext',
      ],
    },
  },
);
