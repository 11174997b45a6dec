/**
 * The slide shell: what every slide page shares around its demo. The page's static parts (title,
 * prose in both languages, previous/next links) come from the build (vite-plugins/slide-pages.ts); this
 * module wires the live parts: language and units switches, keyboard and swipe navigation, present
 * mode, copy link and embed code, the URL notice, the polite announcer and the demo's lifecycle.
 */
import { flushUrlState } from '../demo/demo-state';
import { h } from './dom';
import { registerServiceWorker } from './offline';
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

const PRESENT_KEY = 'lesson.present';
/** Tall enough for a demo and its controls in an embed of the usual width (about 800 px). */
const EMBED_HEIGHT = 900;
const EDITABLE = 'input, select, textarea, [contenteditable=""], [contenteditable="true"]';

/** Builds the shell around the page's demo and starts the demo. */
export function mountSlide(createDemo: (context: DemoContext) => Demo): MountedSlide {
  const embedded = new URLSearchParams(location.search).get('embed') === '1';
  document.documentElement.classList.toggle('embed', embedded);
  registerServiceWorker();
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
    cleanups.push(mountActions());
    cleanups.push(mountNavigation());
    cleanups.push(mountPresentMode());
  }

  const demo = createDemo(context);
  const leave = () => {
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

/** `f` fills the screen with the slide at projector size; Esc (or `f` again) leaves. */
function mountPresentMode(): () => void {
  const root = document.documentElement;
  // Present mode lasts across slides (a teacher goes through them with a clicker): remembered for
  // this tab. Full screen itself needs a key press on each page, so only the layout carries over.
  const remember = (on: boolean) => {
    try {
      if (on) sessionStorage.setItem(PRESENT_KEY, '1');
      else sessionStorage.removeItem(PRESENT_KEY);
    } catch {
      // Storage disabled: present mode lasts for this page only.
    }
  };
  try {
    if (sessionStorage.getItem(PRESENT_KEY) === '1') root.classList.add('presenting');
  } catch {
    // As above.
  }
  const enter = () => {
    remember(true);
    root.classList.add('presenting');
    if (document.fullscreenEnabled && !document.fullscreenElement) {
      root.requestFullscreen().catch(() => {
        // Full screen refused (an iframe, a policy): the large layout alone still helps.
      });
    }
  };
  // Set while our own exit from full screen is under way, so its fullscreenchange (which may come
  // after a quick `f` has entered present mode again) does not end present mode.
  let exiting = false;
  const leave = () => {
    remember(false);
    root.classList.remove('presenting');
    if (document.fullscreenElement) {
      exiting = true;
      document.exitFullscreen().catch(() => {
        exiting = false;
      });
    }
  };
  const onKey = (event: KeyboardEvent) => {
    if (event.altKey || event.ctrlKey || event.metaKey) return;
    const target = event.target as Element | null;
    if (target?.closest(EDITABLE)) return;
    if (event.key === 'f' || event.key === 'F') {
      event.preventDefault();
      if (root.classList.contains('presenting')) leave();
      else enter();
    } else if (event.key === 'Escape' && root.classList.contains('presenting')) {
      leave();
    }
  };
  // Leaving full screen (Esc, the browser's own control) leaves present mode too; but a page that
  // arrived in present mode without full screen stays in it.
  let wasFullscreen = false;
  const onFullscreen = () => {
    if (document.fullscreenElement) {
      wasFullscreen = true;
    } else if (exiting) {
      exiting = false;
      wasFullscreen = false;
    } else if (wasFullscreen) {
      // Full screen ended by the browser (its Esc, its own control): present mode ends with it.
      wasFullscreen = false;
      leave();
    }
  };
  document.addEventListener('keydown', onKey);
  document.addEventListener('fullscreenchange', onFullscreen);
  const button = document.querySelector<HTMLButtonElement>('#slide-actions .present');
  const onClick = () => (root.classList.contains('presenting') ? leave() : enter());
  button?.addEventListener('click', onClick);
  // Always a way out on screen (a tablet has no Esc key, and iOS no full screen to leave).
  const exit = h('button', { type: 'button', className: 'leave-present' });
  const renderExit = () => (exit.textContent = t('leavePresent'));
  renderExit();
  exit.addEventListener('click', leave);
  document.body.append(exit);
  const unsubscribe = onPreferencesChange(renderExit);
  return () => {
    document.removeEventListener('keydown', onKey);
    document.removeEventListener('fullscreenchange', onFullscreen);
    button?.removeEventListener('click', onClick);
    unsubscribe();
    exit.remove();
  };
}

/** The embed snippet for this demo in its current state. */
export function embedCode(href: string = location.href): string {
  const url = new URL(href);
  url.searchParams.set('embed', '1');
  url.hash = '';
  const title = document.body.dataset[getLanguage() === 'en' ? 'titleEn' : 'titlePt'] ?? 'Demo';
  const escapedTitle = title.replace(/&/g, '&amp;').replace(/"/g, '&quot;');
  return (
    `<iframe src="${url.href.replace(/&/g, '&amp;')}" title="${escapedTitle}" width="100%" height="${EMBED_HEIGHT}" ` +
    `style="border:0" loading="lazy" allow="fullscreen"></iframe>`
  );
}

async function copyText(text: string): Promise<boolean> {
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    return false;
  }
}

/** Copy link, copy embed code and present, under the slide. */
function mountActions(): () => void {
  const footer = document.getElementById('slide-actions');
  if (!footer) return () => {};
  const status = h('span', { className: 'action-status', role: 'status' });
  const fallback = h('textarea', {
    className: 'copy-fallback',
    readonly: true,
    rows: 3,
    hidden: true,
  });
  const button = (label: () => string, className: string, action: () => void) => {
    const element = h('button', { type: 'button', className });
    element.addEventListener('click', action);
    return { element, render: () => (element.textContent = label()) };
  };
  let said: 'linkCopied' | 'embedCopied' | 'copyFailed' | null = null;
  const copy = async (text: string, done: 'linkCopied' | 'embedCopied') => {
    fallback.hidden = true;
    if (await copyText(text)) {
      said = done;
    } else {
      said = 'copyFailed';
      fallback.value = text;
      fallback.hidden = false;
      fallback.select();
    }
    status.textContent = t(said);
  };
  const buttons = [
    button(
      () => t('copyLink'),
      'copy-link',
      () => {
        flushUrlState();
        void copy(location.href, 'linkCopied');
      },
    ),
    button(
      () => t('copyEmbed'),
      'copy-embed',
      () => {
        flushUrlState();
        void copy(embedCode(), 'embedCopied');
      },
    ),
    button(
      () => t('present'),
      'present',
      () => {},
    ),
  ];
  footer.replaceChildren(...buttons.map((b) => b.element), status, fallback);
  const render = () => {
    buttons.forEach((b) => b.render());
    status.textContent = said ? t(said) : '';
  };
  render();
  return onPreferencesChange(render);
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
