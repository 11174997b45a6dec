/**
 * Vite plugin that turns `src/slides/manifest.ts` into pages:
 * - one HTML entry per slide at `slides/<slug>/index.html`, generated from `vite-plugins/slide.html`
 *   (no HTML file per slide is kept on disk; the dev server serves the same page);
 * - the title page's table of contents, rendered into `index.html` at build time, so the title page
 *   needs no JavaScript;
 * - every page's one style sheet (slides, title, playground): the shared `src/ui/site.css`, then
 *   the sheets of the modules its script imports and its own (`pageSheets`, `withPageSheet`).
 */
import { existsSync, readFileSync } from 'node:fs';
import { dirname, relative, resolve } from 'node:path';
import type { Plugin, ViteDevServer } from 'vite';
import { parts, slidePath, slides, type Slide } from '../src/slides/manifest.ts';
import { readSlideText } from './slide-text.ts';

const TEMPLATE = resolve(import.meta.dirname, 'slide.html');
const TOC_MARKER = '<!-- table-of-contents -->';
const SHARED_SHEET = '<link rel="stylesheet" href="/src/ui/site.css" />';

/** The source files a TypeScript module imports (statically or with `import()`), resolved. */
function importsOf(file: string): string[] {
  const source = readFileSync(file, 'utf8');
  const specifiers = [
    ...source.matchAll(
      /(?:^|[^\w$.])(?:import|export)\s*(?:[\w$*{}\s,]+?\s*from\s*)?['"](\.{1,2}\/[^'"]+)['"]/g,
    ),
    ...source.matchAll(/\bimport\(\s*['"](\.{1,2}\/[^'"]+)['"]\s*\)/g),
  ].map((match) => resolve(dirname(file), match[1] ?? ''));
  return specifiers.flatMap((path) => {
    const found = [path, `${path}.ts`, path.replace(/\.js$/, '.ts')].find(
      (candidate) => candidate.endsWith('.ts') && existsSync(candidate),
    );
    return found ? [found] : [];
  });
}

/**
 * The style sheets a page's script needs, in the order they are linked (after the shared sheet):
 * the sheet beside each module it imports, `<module>.css` next to `<module>.ts` (a widget's style
 * comes with the widget, to the pages that use it), each after the sheets of what it imports; then
 * the `style.css` of the entry's folder (a slide's own rules, which no other page loads). Paths
 * are relative to `root`.
 */
export function pageSheets(root: string, entry: string): string[] {
  const sheets: string[] = [];
  const seen = new Set<string>();
  const visit = (file: string) => {
    if (seen.has(file)) return;
    seen.add(file);
    importsOf(file).forEach(visit);
    const sheet = file.replace(/\.ts$/, '.css');
    if (existsSync(sheet)) sheets.push(sheet);
  };
  visit(entry);
  const own = resolve(dirname(entry), 'style.css');
  if (existsSync(own)) sheets.push(own);
  return sheets.map((sheet) => relative(root, sheet).split('\\').join('/'));
}

const PAGE_SHEET = /\.page\.css$/;

/**
 * `html` with its one style sheet: the shared sheet's link becomes a link to `<entry>.page.css`
 * (beside the page's module script, served by this plugin), which imports the shared sheet and then
 * `pageSheets` in order. One sheet per page, so the cascade is the order written here (Vite would
 * order separate links by the chunks they land in).
 */
export function withPageSheet(html: string): string {
  const script = /<script type="module" src="\/([^"]+)\.ts"><\/script>/.exec(html)?.[1];
  if (!script || !html.includes(SHARED_SHEET)) return html;
  return html.replace(SHARED_SHEET, `<link rel="stylesheet" href="/${script}.page.css" />`);
}

/** The page sheet of the module script `entry` (a path relative to `root`): its @imports. */
export function pageSheet(root: string, entry: string): string {
  const sheets = ['src/ui/site.css', ...pageSheets(root, resolve(root, entry))];
  return sheets.map((sheet) => `@import '/${sheet}';\n`).join('');
}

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
      if (PAGE_SHEET.test(id) && id.startsWith('/') && !id.startsWith(root))
        return resolve(root, id.slice(1));
      return ids.has(id) || PAGE_SHEET.test(id) ? id : null;
    },
    load(id) {
      if (PAGE_SHEET.test(id))
        return pageSheet(root, relative(root, id).replace(PAGE_SHEET, '.ts'));
      const index = ids.get(id);
      return index === undefined ? null : pageFor(index);
    },
    transformIndexHtml: {
      order: 'pre',
      handler(html) {
        const page = withPageSheet(html);
        return page.includes(TOC_MARKER) ? page.replace(TOC_MARKER, tableOfContents()) : page;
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
