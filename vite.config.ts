import { readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { defineConfig, minifySync, type Plugin } from 'vite';
import { contentSecurityPolicy } from './vite-plugins/csp.ts';
import { katexFontPreload } from './vite-plugins/font-preload.ts';
import { katexTrimmed, slideTextClasses } from './vite-plugins/katex-css.ts';
import { precacheServiceWorker } from './vite-plugins/precache.ts';
import { smallPreloadHelper } from './vite-plugins/preload-helper.ts';
import { slidePages } from './vite-plugins/slide-pages.ts';
import { slides } from './src/slides/manifest.ts';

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
 * `public/boot.js`, which every page runs before it paints, is copied into the build as it is
 * written, comments and all; this minifies the copy (705 → 311 bytes gzip), before the service
 * worker's list of files is made (closeBundle). The dev server serves the readable file.
 */
function minifiedBoot(): Plugin {
  let outDir = '';
  return {
    name: 'minified-boot',
    apply: 'build',
    configResolved(config) {
      outDir = resolve(config.root, config.build.outDir);
    },
    writeBundle() {
      const file = resolve(outDir, 'boot.js');
      const { code, errors } = minifySync('boot.js', readFileSync(file, 'utf8'));
      if (errors.length > 0)
        this.error(`public/boot.js: ${errors.map((e) => e.message).join('; ')}`);
      writeFileSync(file, code);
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
  plugins: [
    slidePages(root),
    trailingSlash(PAGES),
    katexTrimmed(() => slideTextClasses(root)),
    katexFontPreload(),
    minifiedBoot(),
    smallPreloadHelper(),
    contentSecurityPolicy(),
    precacheServiceWorker(),
  ],
  build: {
    target: 'es2022',
    sourcemap: true,
    // Every browser the site supports knows <link rel="modulepreload"> (Safari since 17, Firefox
    // since 115); the polyfill would add 0.4 KB gzip to every page for none of them.
    modulePreload: { polyfill: false },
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
        // One `core` chunk holds every module that three slide pages in four use (shell, URL state,
        // stage, renderer, common widgets): gzip packs one 33 KB file about 3 KB tighter than the
        // eight small chunks Rolldown would make, and the title page loads it too, so the first
        // slide then finds it cached. The rest is split by Rolldown as it sees fit. The keys
        // `<rotation-demo>` reads sit apart, so the element does not load the core.
        codeSplitting: {
          groups: [
            { name: 'reserved-keys', test: /src\/ui\/reserved-keys\.ts$/, priority: 3 },
            // The sphere slides' scene pieces (markers, glass, traced paths) in one file rather
            // than two: one request and about 140 bytes gzip fewer on eleven pages, which keeps
            // multi-key-interpolation under 40 KB; euler-interpolation, which needs only the trace,
            // loads 0.5 KB more (35.6 KB). Below core's priority, so core keeps its modules.
            {
              name: 'sphere-scene',
              test: /src\/(ui\/sphere-scene|gl\/geometry\/trace)\.ts$/,
              priority: 0,
            },
            {
              name: 'core',
              test: /\.[jt]s$/,
              minShareCount: Math.ceil(0.75 * slides.length),
              priority: 1,
            },
          ],
        },
      },
    },
  },
  server: { port: 5173 },
  preview: { port: 4173, strictPort: true },
}));
