import { readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { defineConfig, minifySync, type Plugin } from 'vite';
import { contentSecurityPolicy } from './vite-plugins/csp.ts';
import { katexFontPreload } from './vite-plugins/font-preload.ts';
import { katexTrimmed, slideTextClasses } from './vite-plugins/katex-css.ts';
import { precacheServiceWorker } from './vite-plugins/precache.ts';
import { smallPreloadHelper } from './vite-plugins/preload-helper.ts';
import { slidePages, type ExtraPage } from './vite-plugins/slide-pages.ts';
import { slides } from './src/slides/manifest.ts';

const root = import.meta.dirname;

/** `BASE=/repo-name/ npm run build` hosts the site under a sub-folder (GitHub Pages). */
function base(): string {
  const value = process.env.BASE ?? '/';
  return value.endsWith('/') ? value : `${value}/`;
}

/** The site's pages in the slide's frame besides the slides. */
const PLAYGROUND: ExtraPage = {
  folder: 'playground',
  script: 'src/playground/main.ts',
  text: 'src/playground/text.md',
  title: { pt: 'Playground: o arcball', en: 'Playground: the arcball' },
  summary: {
    pt: 'O arcball de Shoemake em tamanho grande: arraste a esfera para girar um cubo, um avião ou o seu próprio modelo OBJ, e leia a orientação como quatérnio, eixo–ângulo e ângulos de Euler.',
    en: 'Shoemake’s arcball at full size: drag the sphere to turn a cube, an airplane or your own OBJ model, and read the orientation as a quaternion, an axis–angle and Euler angles.',
  },
  where: {
    pt: 'Playground · o arcball do slide “Quatérnios como rotações?”',
    en: 'Playground · the arcball of the slide “Quaternions as rotations?”',
  },
  bodyClass: 'playground-page',
};

/** The smallest slide the runtime allows, built in test builds only (README, "Adding a slide"). */
const EXAMPLE_SLIDE: ExtraPage = {
  folder: 'harness/example-slide',
  script: 'tests/e2e/harness/example-slide/main.ts',
  text: 'tests/e2e/harness/example-slide/text.md',
  title: { pt: 'Um slide de exemplo', en: 'An example slide' },
  summary: { pt: 'Um giro em torno de z.', en: 'A turn about z.' },
  where: { pt: 'Exemplo', en: 'Example' },
};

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
    slidePages(root, mode === 'test' ? [PLAYGROUND, EXAMPLE_SLIDE] : [PLAYGROUND]),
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
            { name: 'reserved-keys', test: /src\/ui\/shell\/reserved-keys\.ts$/, priority: 3 },
            // The sphere slides' scene pieces (markers, glass, traced paths) in one file rather
            // than two: one request and about 140 bytes gzip fewer on eleven pages, which keeps
            // multi-key-interpolation under 40 KB; euler-interpolation, which needs only the trace,
            // loads 0.5 KB more (35.6 KB). Below core's priority, so core keeps its modules.
            {
              name: 'sphere-scene',
              test: /src\/(ui\/scene\/sphere-scene|gl\/geometry\/trace)\.ts$/,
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
