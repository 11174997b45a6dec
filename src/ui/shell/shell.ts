/**
 * The slide shell: what every slide page shares around its demo. The page's static parts (title,
 * prose in both languages, previous/next links) come from the build (vite-plugins/slide-pages.ts); this
 * module wires the live parts: language and units switches, keyboard and swipe navigation, present
 * mode, copy link and embed code, the URL notice, the polite announcer and the demo's lifecycle.
 */
import { EDITABLE, h } from './dom';
import {
  getLanguage,
  getUnits,
  onPreferencesChange,
  setLanguage,
  setUnits,
  type Language,
} from './preferences';
import { t, type Bilingual } from './strings';

/** What a demo gets from the shell. */
export interface DemoContext {
  /** Where the canvas goes (the demo's figure). */
  readonly stage: HTMLElement;
  /** Where sliders, toggles and buttons go. */
  readonly controls: HTMLElement;
  /** Where live numbers go. */
  readonly readouts: HTMLElement;
  /** A full-width row under the stage and the side column, for wide formulas. Empty is hidden. */
  readonly wide: HTMLElement;
  /** Whether the page is shown alone in an iframe (`?embed=1`). */
  readonly embedded: boolean;
  /** Says a short summary to screen readers, politely and at most about once a second. */
  announce(text: string): void;
  /** Shows what the URL asked for that could not be used, in both languages. */
  showNotices(messages: readonly Bilingual[]): void;
}

export interface Demo {
  /** Frees listeners and GL objects; called when the page is left. */
  dispose(): void;
}

export interface MountedSlide {
  readonly context: DemoContext;
  readonly demo: Demo;
}

/** Builds the shell around the page's demo and starts the demo. */
export function mountSlide(createDemo: (context: DemoContext) => Demo): MountedSlide {
  const embedded = new URLSearchParams(location.search).get('embed') === '1';
  document.documentElement.classList.toggle('embed', embedded);
  // The worker waits for the page to load and the browser to be idle; so does its code.
  if (import.meta.env.PROD && 'serviceWorker' in navigator)
    void import('./offline').then(({ registerServiceWorker }) => registerServiceWorker());
  const demoSection = document.getElementById('demo') as HTMLElement;
  const stage = demoSection.querySelector('.demo-stage') as HTMLElement;
  const controls = demoSection.querySelector('.demo-controls') as HTMLElement;
  const readouts = demoSection.querySelector('.demo-readouts') as HTMLElement;
  const wide = demoSection.querySelector('.demo-wide') as HTMLElement;

  const announcer = h('div', {
    className: 'visually-hidden',
    'aria-live': 'polite',
    role: 'status',
  });
  const notices = h('div', { className: 'url-notice', hidden: true });
  demoSection.prepend(notices);
  document.body.append(announcer);

  let pending = '';
  let timer = 0;
  const context: DemoContext = {
    stage,
    controls,
    readouts,
    wide,
    embedded,
    announce(text) {
      // Said once things settle (1 s without a change), not at every step of a drag.
      pending = text;
      window.clearTimeout(timer);
      timer = window.setTimeout(() => {
        timer = 0;
        if (announcer.textContent !== pending) announcer.textContent = pending;
      }, 1000);
    },
    showNotices(messages) {
      renderNotices(notices, messages);
    },
  };

  const cleanups: (() => void)[] = [];
  cleanups.push(mountPreferences());
  cleanups.push(followLanguage());
  if (embedded) cleanups.push(mountEmbedded(demoSection));
  else {
    cleanups.push(mountNavigation());
    // The buttons under the slide and present mode come a moment later, in their own chunk.
    void import('./actions').then(({ mountActions, mountPresentMode }) => {
      if (!left) cleanups.push(mountActions(), mountPresentMode());
    });
  }

  const demo = createDemo(context);
  let left = false;
  const leave = () => {
    left = true;
    demo.dispose();
    for (const cleanup of cleanups) cleanup();
    window.clearTimeout(timer);
  };
  window.addEventListener('pagehide', leave, { once: true });
  // Back to a page kept in the back/forward cache: it was cleaned up on the way out, so start afresh.
  window.addEventListener('pageshow', (event) => {
    if (event.persisted) location.reload();
  });
  return { context, demo };
}

/** The language (PT | EN) and units (° | rad) switches in the header. */
export function mountPreferences(): () => void {
  const container = document.getElementById('preferences');
  if (!container) return () => {};
  const group = (
    label: Bilingual,
    options: { value: string; text: string; lang?: string; title: Bilingual }[],
    current: () => string,
    choose: (value: string) => void,
  ) => {
    const caption = h('span', { className: 'group-label' });
    const buttons = options.map((option) => {
      const button = h('button', { type: 'button', lang: option.lang }, option.text);
      button.addEventListener('click', () => choose(option.value));
      return { button, option };
    });
    const element = h(
      'div',
      { className: 'switch', role: 'group' },
      caption,
      ...buttons.map((b) => b.button),
    );
    const render = () => {
      caption.textContent = t(label);
      element.setAttribute('aria-label', t(label));
      for (const { button, option } of buttons) {
        button.setAttribute('aria-pressed', String(current() === option.value));
        button.title = t(option.title);
      }
    };
    render();
    return { element, render };
  };
  const language = group(
    { pt: 'Idioma', en: 'Language' },
    [
      { value: 'pt', text: 'PT', lang: 'pt-BR', title: { pt: 'Português', en: 'Portuguese' } },
      { value: 'en', text: 'EN', lang: 'en', title: { pt: 'Inglês', en: 'English' } },
    ],
    getLanguage,
    (value) => {
      setLanguage(value as Language);
      writeReservedParam('lang', value);
    },
  );
  const units = group(
    { pt: 'Ângulos', en: 'Angles' },
    [
      { value: 'deg', text: '°', title: { pt: 'Graus', en: 'Degrees' } },
      { value: 'rad', text: 'rad', title: { pt: 'Radianos', en: 'Radians' } },
    ],
    getUnits,
    (value) => {
      setUnits(value as 'deg' | 'rad');
      writeReservedParam('units', value);
    },
  );
  container.replaceChildren(language.element, units.element);
  const unsubscribe = onPreferencesChange(() => {
    language.render();
    units.render();
  });
  return () => {
    unsubscribe();
    container.replaceChildren();
  };
}

/** Keeps `?lang=` and `?units=` in the address in step with the switches, if they are there. */
function writeReservedParam(key: 'lang' | 'units', value: string): void {
  const url = new URL(location.href);
  if (!url.searchParams.has(key)) return;
  url.searchParams.set(key, value);
  history.replaceState(history.state, '', url);
}

/** The document title and the few attributes CSS cannot switch by itself. */
function followLanguage(): () => void {
  const apply = () => {
    const language = getLanguage();
    const title = document.body.dataset[language === 'en' ? 'titleEn' : 'titlePt'];
    if (title) document.title = `${title} — ${t('lessonTitle')}`;
    document
      .querySelector('.slide-nav')
      ?.setAttribute('aria-label', t({ pt: 'Navegação entre slides', en: 'Slide navigation' }));
    document.getElementById('demo')?.setAttribute('aria-label', t('demo'));
  };
  apply();
  return onPreferencesChange(apply);
}

const noticeSubscriptions = new WeakMap<HTMLElement, () => void>();

function renderNotices(container: HTMLElement, messages: readonly Bilingual[]): void {
  noticeSubscriptions.get(container)?.();
  noticeSubscriptions.delete(container);
  if (messages.length === 0) {
    container.hidden = true;
    container.replaceChildren();
    return;
  }
  const list = h('ul', {});
  const render = () => {
    list.replaceChildren(...messages.map((m) => h('li', {}, t(m))));
    heading.textContent = t('urlNotice');
    close.textContent = t('dismiss');
  };
  const heading = h('p', { className: 'notice-heading' });
  const close = h('button', { type: 'button', className: 'notice-close' });
  close.addEventListener('click', () => {
    container.hidden = true;
    unsubscribe();
  });
  container.replaceChildren(heading, list, close);
  container.setAttribute('role', 'status');
  container.hidden = false;
  const unsubscribe = onPreferencesChange(render);
  noticeSubscriptions.set(container, unsubscribe);
  render();
}

/** The neighbouring slides' addresses, from the page's own links. */
function neighbour(rel: 'prev' | 'next'): string | null {
  return document.querySelector<HTMLAnchorElement>(`.slide-nav a[rel="${rel}"]`)?.href ?? null;
}

/** Goes to another slide, carrying the reader's language and units when they are in the URL. */
function go(href: string | null): void {
  if (!href) return;
  const target = new URL(href);
  const here = new URLSearchParams(location.search);
  for (const key of ['lang', 'units'] as const) {
    const value = here.get(key);
    if (value) target.searchParams.set(key, value);
  }
  location.assign(target.href);
}

/**
 * ←/→ and PageUp/PageDown (what presentation clickers send) go to the previous and next slide,
 * Home/End to the first and last; keys typed into a field, or into a demo that takes them
 * (`data-keys="own"`), are left alone. A horizontal swipe outside the demo's stage does the same.
 */
function mountNavigation(): () => void {
  const onKey = (event: KeyboardEvent) => {
    if (event.defaultPrevented || event.altKey || event.ctrlKey || event.metaKey) return;
    const target = event.target as Element | null;
    if (target?.closest(EDITABLE) || target?.closest('[data-keys="own"]')) return;
    const first = document.body.dataset.first;
    const last = document.body.dataset.last;
    switch (event.key) {
      case 'ArrowRight':
      case 'PageDown':
        event.preventDefault();
        go(neighbour('next'));
        break;
      case 'ArrowLeft':
      case 'PageUp':
        event.preventDefault();
        go(neighbour('prev'));
        break;
      case 'Home':
        if (first) {
          event.preventDefault();
          go(new URL(first, location.href).href);
        }
        break;
      case 'End':
        if (last) {
          event.preventDefault();
          go(new URL(last, location.href).href);
        }
        break;
    }
  };
  let start: { x: number; y: number; time: number } | null = null;
  const onDown = (event: PointerEvent) => {
    const target = event.target as Element | null;
    if (
      event.pointerType === 'mouse' ||
      target?.closest('.demo-stage, input, select, textarea, button')
    ) {
      start = null;
      return;
    }
    start = { x: event.clientX, y: event.clientY, time: event.timeStamp };
  };
  const onUp = (event: PointerEvent) => {
    if (!start) return;
    const dx = event.clientX - start.x;
    const dy = event.clientY - start.y;
    const quick = event.timeStamp - start.time < 800;
    start = null;
    if (quick && Math.abs(dx) > 60 && Math.abs(dx) > 2 * Math.abs(dy))
      go(neighbour(dx < 0 ? 'next' : 'prev'));
  };
  document.addEventListener('keydown', onKey);
  document.addEventListener('pointerdown', onDown);
  document.addEventListener('pointerup', onUp);
  return () => {
    document.removeEventListener('keydown', onKey);
    document.removeEventListener('pointerdown', onDown);
    document.removeEventListener('pointerup', onUp);
  };
}

/**
 * `?embed=1`: the demo alone. A link opens the full lesson, and the page tells its parent frame
 * its height (the `<rotation-demo>` element listens) so the iframe can fit it.
 */
function mountEmbedded(demoSection: HTMLElement): () => void {
  const full = new URL(location.href);
  full.searchParams.delete('embed');
  const link = h('a', {
    className: 'open-lesson',
    href: full.href,
    target: '_blank',
    rel: 'noopener',
  });
  const render = () => (link.textContent = `${t('openLesson')} ↗`);
  render();
  demoSection.append(link);
  const post = () => {
    if (window.parent !== window) {
      window.parent.postMessage(
        // The content's own height (scrollHeight would report the frame's height when taller).
        {
          type: 'rotation-demo:height',
          height: Math.ceil(document.body.getBoundingClientRect().bottom + scrollY),
        },
        '*',
      );
    }
  };
  const observer = new ResizeObserver(post);
  observer.observe(document.body);
  const unsubscribe = onPreferencesChange(render);
  return () => {
    observer.disconnect();
    unsubscribe();
    link.remove();
  };
}
