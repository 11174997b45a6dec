/**
 * The slide page's actions, loaded beside the shell: the buttons under the slide (copy link, copy
 * embed code, present) and present mode (`f`, Esc, the way out on screen).
 */
import { flushUrlState } from '../demo/demo-state';
import { EDITABLE, h } from './dom';
import { getLanguage, onPreferencesChange } from './preferences';
import { t } from './strings';

const PRESENT_KEY = 'lesson.present';
/** Tall enough for a demo and its controls in an embed of the usual width (about 800 px). */
const EMBED_HEIGHT = 900;

/** `f` fills the screen with the slide at projector size; Esc (or `f` again) leaves. */
export function mountPresentMode(): () => void {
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
export function mountActions(): () => void {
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
