/**
 * The lesson offline: the built site registers its service worker (`vite-plugins/service-worker.js`),
 * which keeps every file after the first visit. When a new version of the site has been deployed,
 * its worker installs and waits; a bar at the bottom of the page offers to reload into it. Nothing
 * happens in the dev server (no worker there) or where the browser has no service workers.
 */
import { h } from './dom';
import { onPreferencesChange } from './preferences';
import { t } from './strings';

export function registerServiceWorker(): void {
  if (!import.meta.env.PROD || !('serviceWorker' in navigator)) return;
  // The first install fetches and stores the whole lesson (2.4 MB), which holds up the page's own
  // start if it runs alongside: it waits until the page has loaded and the browser is idle.
  const start = () =>
    'requestIdleCallback' in window
      ? requestIdleCallback(register, { timeout: 5000 })
      : setTimeout(register, 1000);
  if (document.readyState === 'complete') start();
  else addEventListener('load', start, { once: true });
}

function register(): void {
  const workers = navigator.serviceWorker;
  let reloadAsked = false;
  workers.addEventListener('controllerchange', () => {
    // The first visit's worker also takes control; only a reload the reader asked for reloads.
    if (reloadAsked) location.reload();
  });
  const offer = (worker: ServiceWorker) =>
    showUpdateBar(() => {
      reloadAsked = true;
      worker.postMessage('skip-waiting');
    });
  workers
    .register(`${import.meta.env.BASE_URL}sw.js`)
    .then((registration) => {
      if (registration.waiting && workers.controller) offer(registration.waiting);
      registration.addEventListener('updatefound', () => {
        const installing = registration.installing;
        installing?.addEventListener('statechange', () => {
          if (installing.state === 'installed' && workers.controller) offer(installing);
        });
      });
    })
    // Private windows and some embeds refuse workers: the lesson then simply stays online-only.
    .catch(() => {});
}

let bar: HTMLElement | null = null;

function showUpdateBar(update: () => void): void {
  if (bar) return;
  const text = h('span', {});
  const reload = h('button', { type: 'button', className: 'update-reload' });
  const later = h('button', { type: 'button', className: 'update-later' });
  bar = h('div', { className: 'update-bar', role: 'status' }, text, reload, later);
  const render = () => {
    text.textContent = t('updateReady');
    reload.textContent = t('updateReload');
    later.textContent = t('updateLater');
  };
  render();
  const unsubscribe = onPreferencesChange(render);
  reload.addEventListener('click', () => {
    reload.disabled = true;
    update();
  });
  later.addEventListener('click', () => {
    unsubscribe();
    bar?.remove();
  });
  document.body.append(bar);
}
