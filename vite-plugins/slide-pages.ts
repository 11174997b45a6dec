/**
 * Vite plugin that turns `src/slides/manifest.ts` into pages:
 * - one HTML entry per slide at `slides/<slug>/index.html`, generated from `vite-plugins/slide.html`
 *   (no HTML file per slide is kept on disk; the dev server serves the same page);
 * - the title page's table of contents, rendered into `index.html` at build time, so the title page
 *   needs no JavaScript.
 */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Plugin, ViteDevServer } from 'vite';
import { parts, slidePath, slides, type Slide } from '../src/slides/manifest.ts';
import { readSlideText } from './slide-text.ts';

const TEMPLATE = resolve(import.meta.dirname, 'slide.html');
const TOC_MARKER = '<!-- table-of-contents -->';

/** HTML-escapes text that goes into a page (titles are data, never markup). */
export function escapeHtml(text: string): string {
  return text.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}

/** Both languages of a text; CSS shows the one `<html lang>` names (see site.css). */
export function bilingual(text: { pt: string; en: string }, html = false): string {
  const pt = html ? text.pt : escapeHtml(text.pt);
  const en = html ? text.en : escapeHtml(text.en);
  return `<span data-lang="pt">${pt}</span><span data-lang="en" lang="en">${en}</span>`;
}

/** A summary in both languages, its exponents (`e^{iφ}`, written so in the manifest) raised. */
function summaryHtml(text: { pt: string; en: string }): string {
  const raise = (s: string) => escapeHtml(s).replace(/\^\{([^{}]+)\}/g, '<sup>$1</sup>');
  return bilingual({ pt: raise(text.pt), en: raise(text.en) }, true);
}

/** The same for block content (the slide's prose). */
function bilingualBlock(text: { pt: string; en: string }): string {
  return `<div data-lang="pt">${text.pt}</div><div data-lang="en" lang="en">${text.en}</div>`;
}

function slidePage(root: string, slide: Slide, index: number): string {
  const part = parts.find((p) => p.id === slide.part);
  const textFile = resolve(root, 'src/slides', slide.slug, 'text.md');
  const text = readSlideText(textFile);
  const previous = slides[index - 1];
  const next = slides[index + 1];
  const link = (target: Slide, rel: 'prev' | 'next', label: { pt: string; en: string }) =>
    `<a rel="${rel}" href="../${target.slug}/"><span class="nav-direction">${bilingual(label)}</span>` +
    `<span class="nav-title">${bilingual(target.title)}</span></a>`;
  const nav = [
    previous ? link(previous, 'prev', { pt: '← Anterior', en: '← Previous' }) : '<span></span>',
    next ? link(next, 'next', { pt: 'Próximo →', en: 'Next →' }) : '<span></span>',
  ].join('');
  const where = bilingual({
    pt: `${part?.title.pt ?? ''} · Slide ${index + 1} de ${slides.length}`,
    en: `${part?.title.en ?? ''} · Slide ${index + 1} of ${slides.length}`,
  });
  return readFileSync(TEMPLATE, 'utf8')
    .replaceAll('%SLUG%', slide.slug)
    .replaceAll('%NUMBER%', String(index + 1))
    .replaceAll('%TOTAL%', String(slides.length))
    .replaceAll('%FIRST%', `../${slides[0]?.slug ?? slide.slug}/`)
    .replaceAll('%LAST%', `../${slides[slides.length - 1]?.slug ?? slide.slug}/`)
    .replaceAll('%TITLE_TEXT_PT%', escapeHtml(slide.title.pt))
    .replaceAll('%TITLE_TEXT_EN%', escapeHtml(slide.title.en))
    .replaceAll('%DESCRIPTION%', escapeHtml(slide.summary.pt))
    .replaceAll('%TITLE%', bilingual(slide.title))
    .replaceAll('%WHERE%', where)
    .replaceAll('%NAV_LABEL%', 'Slides')
    .replaceAll('%NAV%', nav)
    .replaceAll('%TEXT%', bilingualBlock(text));
}

/** The table of contents: each part with its summary and its slides, numbered in lesson order. */
export function tableOfContents(): string {
  const items = parts.map((part) => {
    const rows = slides
      .map((slide, i) => ({ slide, number: i + 1 }))
      .filter(({ slide }) => slide.part === part.id)
      .map(
        ({ slide, number }) =>
          `<li value="${number}"><a href="./${slidePath(slide.slug)}">${bilingual(slide.title)}</a>` +
          `<span class="toc-summary">${summaryHtml(slide.summary)}</span></li>`,
      );
    const list = rows.length > 0 ? `\n      <ol class="toc-slides">${rows.join('')}</ol>` : '';
    return `<li class="toc-part">
      <h3>${bilingual(part.title)}</h3>
      <p>${summaryHtml(part.summary)}</p>${list}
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
    return slidePage(root, slide, index);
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
        const slash = local.endsWith('/');
        const index = byUrl.get(slash ? local : `${local}/`);
        if (index === undefined) return next();
        if (!slash) {
          // As a static host would: the page's relative links need the trailing slash.
          const query = (req.url ?? '').slice(url.length);
          res.statusCode = 301;
          res.setHeader('Location', `${url}/${query}`);
          res.end();
          return;
        }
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
