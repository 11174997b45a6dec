/**
 * Vite wraps each `import()` of the build in its preload helper (`\0vite/preload-helper.js`),
 * which fetches the imported chunk's own imports and style sheets beside it. The helper Vite ships
 * also handles CSP nonces, CSS already linked by other means, relative bases and a
 * `vite:preloadError` event: 0.97 KB gzip on every page with a lazy part (the plots, the
 * exercise's editor, the OBJ reader), none of which this site uses. This one does what the site
 * needs, in 0.29 KB: style sheets linked and waited for (uPlot's, before its chart is
 * built), chunks asked for with `modulepreload` so they load in parallel, each once.
 *
 * It relies on the helper's module id and its signature, `__vitePreload(load, deps)`, where deps
 * are paths under the base. Should Vite change the id, its own helper comes back (page-weight.mjs
 * shows the kilobyte); should it change the signature, the end-to-end tests fail (the plots,
 * their uPlot styles and the editor would not appear).
 */
import type { Plugin } from 'vite';

const HELPER_ID = '\0vite/preload-helper.js';

/** The helper's source for a site served at `base` (ending in '/'). */
export function preloadHelperSource(base: string): string {
  return `const seen = {};
export const __vitePreload = (load, deps) =>
  Promise.all(
    (deps || []).map((dep) => {
      const href = ${JSON.stringify(base)} + dep;
      if (seen[href]) return seen[href];
      const link = document.createElement('link');
      const css = dep.endsWith('.css');
      link.href = href;
      link.rel = css ? 'stylesheet' : 'modulepreload';
      document.head.append(link);
      return (seen[href] = css
        ? new Promise((done, fail) => {
            link.onload = done;
            link.onerror = () => {
              delete seen[href];
              link.remove();
              fail(new Error('Unable to load ' + href));
            };
          })
        : 0);
    }),
  ).then(load);
`;
}

export function smallPreloadHelper(): Plugin {
  let base = '/';
  return {
    name: 'small-preload-helper',
    apply: 'build',
    enforce: 'pre',
    configResolved(config) {
      base = config.base;
    },
    load: {
      filter: { id: /^\0vite\/preload-helper\.js$/ },
      handler(id) {
        return id === HELPER_ID ? preloadHelperSource(base) : null;
      },
    },
  };
}
