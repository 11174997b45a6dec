/**
 * The lesson's service worker: after one visit, every page, script, style sheet and font of the
 * built site is in the cache, so the whole lesson opens with no network. `vite-plugins/precache.ts` writes
 * it into the build as `sw.js`, with the list of files and a version made from their contents.
 *
 * Requests are answered from the cache first (the files are hashed, and a page's HTML changes only
 * with a new build, which brings a new version of this file). A new version installs beside the old
 * one and waits: the page offers to reload, and only then does it take over ('skip-waiting').
 */
const VERSION = '__VERSION__';
const FILES = /** @type {string[]} */ (JSON.parse('__FILES__'));
const CACHE = `lesson-${VERSION}`;

/** The address a file is asked for by: `slides/x/index.html` is the page `slides/x/`. */
function addressOf(file) {
  const page = file === 'index.html' || file.endsWith('/index.html');
  return new URL(page ? file.slice(0, -'index.html'.length) : file, self.registration.scope).href;
}

/**
 * Every file of the build into the cache, all or none, each kept without its Vary header. Vite's
 * server and some hosts send "Vary: Origin", and a module script is asked for with an Origin, so
 * the route below would never find it; these files are the same whoever asks.
 */
async function precache(cache) {
  const fetched = await Promise.all(
    FILES.map(async (file) => {
      const address = addressOf(file);
      // Asked of the server (revalidated), not of the HTTP cache: the pages and boot.js have no
      // hash in their names, and a host's max-age could hand this version the previous one's.
      const response = await fetch(address, { cache: 'no-cache' });
      if (!response.ok) throw new Error(`${address}: ${response.status}`);
      return { address, response };
    }),
  );
  await Promise.all(
    fetched.map(({ address, response }) => {
      const headers = new Headers(response.headers);
      headers.delete('Vary');
      const { status, statusText } = response;
      return cache.put(address, new Response(response.body, { status, statusText, headers }));
    }),
  );
}

self.addEventListener('install', (event) => {
  event.waitUntil(caches.open(CACHE).then(precache));
  // Where the browser has static routes (Chromium 123+), what needs no rewriting comes straight
  // from this version's cache, without waking this worker: the hashed scripts, style sheets and
  // fonts, boot.js (it holds up the parser), and the pages asked for with no query. The fetch event
  // cost 40–70 ms of every change of slide on the bench machine (bench/README). A page with a query
  // (?lang=en, a demo's state) or without its final slash still comes through 'fetch' below, which
  // drops them. A browser without routes, or one that refuses these, answers all through 'fetch'.
  const path = (relative) => new URL(relative, self.registration.scope).pathname;
  const fromCache = (condition) => ({ condition, source: { cacheName: CACHE } });
  try {
    event
      .addRoutes?.([
        fromCache({ urlPattern: { pathname: path('assets/*') } }),
        fromCache({ urlPattern: { pathname: path('boot.js') } }),
        fromCache({ requestMode: 'navigate', urlPattern: { pathname: path('./'), search: '' } }),
        fromCache({ requestMode: 'navigate', urlPattern: { pathname: path('*/'), search: '' } }),
      ])
      ?.catch(() => {});
  } catch {
    // As above: 'fetch' answers.
  }
});

self.addEventListener('activate', (event) => {
  event.waitUntil(
    caches
      .keys()
      .then((names) =>
        Promise.all(
          names
            .filter((name) => name.startsWith('lesson-') && name !== CACHE)
            .map((name) => caches.delete(name)),
        ),
      )
      .then(() => self.clients.claim()),
  );
});

self.addEventListener('message', (event) => {
  if (event.data === 'skip-waiting') void self.skipWaiting();
});

self.addEventListener('fetch', (event) => {
  const request = event.request;
  if (request.method !== 'GET') return;
  const url = new URL(request.url);
  if (url.origin !== self.location.origin) return;
  // A page is the same file whatever its query (?lang=en, the demo's state) or missing slash.
  const key =
    request.mode === 'navigate'
      ? url.origin + url.pathname + (url.pathname.endsWith('/') ? '' : '/')
      : url.origin + url.pathname;
  event.respondWith(
    caches
      .open(CACHE)
      .then((cache) => cache.match(key))
      .then((cached) => cached ?? fetch(request))
      .catch(() => new Response('', { status: 503, statusText: 'Offline' })),
  );
});
