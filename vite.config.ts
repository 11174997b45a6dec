import { resolve } from 'node:path';
import { defineConfig } from 'vite';
import { slidePages } from './build/slide-pages.ts';
import { slideText } from './build/slide-text.ts';

const root = import.meta.dirname;

/** `BASE=/repo-name/ npm run build` hosts the site under a sub-folder (GitHub Pages). */
function base(): string {
  const value = process.env.BASE ?? '/';
  return value.endsWith('/') ? value : `${value}/`;
}

/**
 * `--mode test` (what `npm run test:e2e` builds) adds the end-to-end harness pages and writes to
 * dist-test/, so the deployable dist/ never holds them.
 */
export default defineConfig(({ mode }) => ({
  root,
  base: base(),
  plugins: [slidePages(root), slideText()],
  build: {
    target: 'es2022',
    sourcemap: true,
    outDir: mode === 'test' ? 'dist-test' : 'dist',
    rollupOptions: {
      input: {
        // The custom element, at a fixed address for course pages: dist/rotation-demo.js.
        'rotation-demo': resolve(root, 'src/embed/rotation-demo.ts'),
        ...(mode === 'test'
          ? {
              'harness/gl': resolve(root, 'tests/e2e/harness/gl.html'),
              'harness/embed': resolve(root, 'tests/e2e/harness/embed.html'),
            }
          : {}),
      },
      output: {
        entryFileNames: (chunk) =>
          chunk.name === 'rotation-demo' ? 'rotation-demo.js' : 'assets/[name]-[hash].js',
      },
    },
  },
  server: { port: 5173 },
  preview: { port: 4173, strictPort: true },
}));
