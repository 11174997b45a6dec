/**
 * `<rotation-demo slide="gimbal-lock" lang="en">`: one demo of the lesson in any course page, from a
 * single ES module (dist/rotation-demo.js). It opens the slide's embed view (`?embed=1`) in an
 * iframe next to this module, so the demo keeps its own styles, WebGL context and URL state, and
 * grows to the height the demo reports.
 *
 * Attributes: `slide` (a slug of the lesson, required), `lang` (pt or en), `units` (deg or rad),
 * `height` (CSS length before the demo reports its own; default 900px), and any of the slide's own
 * state keys as `data-*` attributes (e.g. `data-j1="45"`).
 */
import { RESERVED_KEYS } from '../ui/shell/reserved-keys';

const SLUG = /^[a-z0-9]+(-[a-z0-9]+)*$/;
const RESERVED = new Set<string>(RESERVED_KEYS);

export class RotationDemo extends HTMLElement {
  static observedAttributes = ['slide', 'lang', 'units', 'height'];
  private frame: HTMLIFrameElement | null = null;
  private readonly onMessage = (event: MessageEvent) => {
    if (!this.frame || event.source !== this.frame.contentWindow) return;
    const data = event.data as { type?: unknown; height?: unknown } | null;
    if (
      data?.type === 'rotation-demo:height' &&
      typeof data.height === 'number' &&
      data.height > 0
    ) {
      this.frame.style.height = `${Math.min(Math.ceil(data.height), 4000)}px`;
    }
  };

  connectedCallback(): void {
    window.addEventListener('message', this.onMessage);
    this.render();
  }

  disconnectedCallback(): void {
    window.removeEventListener('message', this.onMessage);
    this.frame?.remove();
    this.frame = null;
  }

  attributeChangedCallback(): void {
    if (this.isConnected) this.render();
  }

  /** The address of the embedded slide, or null (with the reason) for a bad `slide`. */
  source(): { url: string } | { error: string } {
    const slug = (this.getAttribute('slide') ?? '').trim();
    if (!SLUG.test(slug)) {
      return {
        error: `rotation-demo: the slide attribute must be a lesson slug such as "rotations" (got "${slug}").`,
      };
    }
    // The built module sits at the site's root (dist/rotation-demo.js); in the dev server it is
    // served from src/embed/.
    const root = new URL(import.meta.env.DEV ? '../../' : './', import.meta.url);
    const url = new URL(`slides/${slug}/`, root);
    url.searchParams.set('embed', '1');
    const lang = this.getAttribute('lang');
    if (lang === 'pt' || lang === 'en') url.searchParams.set('lang', lang);
    const units = this.getAttribute('units');
    if (units === 'deg' || units === 'rad') url.searchParams.set('units', units);
    for (const [key, value] of Object.entries(this.dataset)) {
      // The element's own attributes say lang and units; embed is what it is for.
      if (RESERVED.has(key)) continue;
      if (value !== undefined && /^[a-z][a-z0-9]*$/i.test(key)) url.searchParams.set(key, value);
    }
    return { url: url.href };
  }

  private render(): void {
    const source = this.source();
    if ('error' in source) {
      const message = document.createElement('p');
      message.setAttribute('role', 'alert');
      message.textContent = source.error;
      this.replaceChildren(message);
      this.frame = null;
      return;
    }
    if (!this.frame) {
      this.frame = document.createElement('iframe');
      this.frame.loading = 'lazy';
      this.frame.allow = 'fullscreen';
      this.frame.style.border = '0';
      this.frame.style.width = '100%';
      this.frame.style.display = 'block';
      this.replaceChildren(this.frame);
    }
    const slide = this.getAttribute('slide') ?? '';
    this.frame.title =
      this.getAttribute('title') ??
      (this.getAttribute('lang') === 'en'
        ? `Rotations lesson demo: ${slide}`
        : `Demonstração da aula de rotações: ${slide}`);
    // Until the demo reports its height (it does once loaded).
    if (!this.frame.style.height) this.frame.style.height = this.getAttribute('height') ?? '900px';
    if (this.frame.src !== source.url) this.frame.src = source.url;
  }
}

if (!customElements.get('rotation-demo')) customElements.define('rotation-demo', RotationDemo);
