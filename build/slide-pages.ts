/**
 * Vite plugin that turns `src/slides/manifest.ts` into pages:
 * - one HTML entry per slide at `slides/<slug>/index.html`, generated from `build/slide.html`
 *   (no HTML file per slide is kept on disk; the dev server serves the same page);
 * - the title page's table of contents, rendered into `index.html` at build time, so the title page
 *   needs no JavaScript.
 */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Plugin, ViteDevServer } from 'vite';
import { parts, slidePath, slides, type Slide } from '../src/slides/manifest.ts';

const TEMPLATE = resolve(import.meta.dirname, 'slide.html');
const TOC_MARKER = '<!-- table-of-contents -->';

/** HTML-escapes text that goes into a page (titles are data, never markup). */
export function escapeHtml(text: string): string {
  return text.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}

function slidePage(slide: Slide, index: number): string {
  return readFileSync(TEMPLATE, 'utf8')
    .replaceAll('%SLUG%', slide.slug)
    .replaceAll('%NUMBER%', String(index + 1))
    .replaceAll('%TITLE_PT%', escapeHtml(slide.title.pt));
}

/** The table of contents: each part with its summary and its slides, numbered in lesson order. */
export function tableOfContents(): string {
  const items = parts.map((part) => {
    const rows = slides
      .map((slide, i) => ({ slide, number: i + 1 }))
      .filter(({ slide }) => slide.part === part.id)
      .map(
        ({ slide, number }) =>
          `<li value="${number}"><a href="./${slidePath(slide.slug)}">${escapeHtml(slide.title.pt)}</a></li>`,
      );
    const list = rows.length > 0 ? `\n      <ol class="toc-slides">${rows.join('')}</ol>` : '';
    return `<li class="toc-part">
      <h3>${escapeHtml(part.title.pt)}</h3>
      <p>${escapeHtml(part.summary.pt)}</p>${list}
    </li>`;
  });
  return `<ol class="toc">\n    ${items.join('\n    ')}\n  </ol>`;
}

export function slidePages(root: string): Plugin {
  const ids = new Map(slides.map((s, i) => [resolve(root, slidePath(s.slug), 'index.html'), i]));
  const byUrl = new Map(slides.map((s, i) => [`/${slidePath(s.slug)}`, i]));

  function pageFor(index: number): string {
    const slide = slides[index];
    if (!slide) throw new Error(`no slide at index ${index}`);
    return slidePage(slide, index);
  }

  return {
    name: 'slide-pages',
    config() {
      const input: Record<string, string> = { index: resolve(root, 'index.html') };
      for (const [id, i] of ids) input[`slides/${slides[i]?.slug}`] = id;
      return { build: { rollupOptions: { input } } };
    },
    resolveId(id) {
      return ids.has(id) ? id : null;
    },
    load(id) {
      const index = ids.get(id);
      return index === undefined ? null : pageFor(index);
    },
    transformIndexHtml: {
      order: 'pre',
      handler(html) {
        return html.includes(TOC_MARKER) ? html.replace(TOC_MARKER, tableOfContents()) : html;
      },
    },
    configureServer(server: ViteDevServer) {
      server.middlewares.use((req, res, next) => {
        const base = server.config.base;
        const url = (req.url ?? '').split('?')[0] ?? '';
        const local = url.startsWith(base) ? `/${url.slice(base.length)}` : url;
        const index = byUrl.get(local.endsWith('/') ? local : `${local}/`);
        if (index === undefined) return next();
        server
          .transformIndexHtml(url, pageFor(index))
          .then((html) => {
            res.setHeader('Content-Type', 'text/html; charset=utf-8');
            res.end(html);
          })
          .catch(next);
      });
    },
  };
}
