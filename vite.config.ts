import { resolve } from 'node:path';
import { defineConfig, type Plugin } from 'vite';
import { slidePages } from './build/slide-pages.ts';
import { slideText } from './build/slide-text.ts';

const root = import.meta.dirname;

/** `BASE=/repo-name/ npm run build` hosts the site under a sub-folder (GitHub Pages). */
function base(): string {
  const value = process.env.BASE ?? '/';
  return value.endsWith('/') ? value : `${value}/`;
}

/** Pages kept as HTML files on disk besides the slides, by folder (served at `<folder>/`). */
const PAGES = ['playground'];

/**
 * In the dev server, `/playground` goes to `/playground/` as a static host would (the page's
 * relative links need the slash); the folder's index.html is then served by Vite itself.
 */
function trailingSlash(folders: readonly string[]): Plugin {
  return {
    name: 'trailing-slash',
    configureServer(server) {
      server.middlewares.use((req, res, next) => {
        const [path = '', query = ''] = (req.url ?? '').split(/\?(.*)/s);
        const base = server.config.base;
        if (!folders.some((folder) => path === `${base}${folder}`)) return next();
        res.statusCode = 301;
        res.setHeader('Location', `${path}/${query ? `?${query}` : ''}`);
        res.end();
      });
    },
  };
}

/**
 * `--mode test` (what `npm run test:e2e` builds) adds the end-to-end harness pages and writes to
 * dist-test/, so the deployable dist/ never holds them.
 */
export default defineConfig(({ mode }) => ({
  root,
  base: base(),
  plugins: [slidePages(root), slideText(), trailingSlash(PAGES)],
  build: {
    target: 'es2022',
    sourcemap: true,
    outDir: mode === 'test' ? 'dist-test' : 'dist',
    rollupOptions: {
      input: {
        // The custom element, at a fixed address for course pages: dist/rotation-demo.js.
        'rotation-demo': resolve(root, 'src/embed/rotation-demo.ts'),
        ...Object.fromEntries(PAGES.map((page) => [page, resolve(root, page, 'index.html')])),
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
