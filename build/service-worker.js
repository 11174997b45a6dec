/**
 * The lesson's service worker: after one visit, every page, script, style sheet and font of the
 * built site is in the cache, so the whole lesson opens with no network. `build/precache.ts` writes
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

self.addEventListener('install', (event) => {
  event.waitUntil(
    caches.open(CACHE).then((cache) => cache.addAll(FILES.map((file) => addressOf(file)))),
  );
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
