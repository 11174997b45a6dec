/**
 * Vite plugin that turns `src/slides/manifest.ts` into pages:
 * - one HTML entry per slide at `slides/<slug>/index.html`, generated from `vite-plugins/slide.html`
 *   (no HTML file per slide is kept on disk; the dev server serves the same page), and the same for
 *   the site's other pages in the slide's frame (`ExtraPage`: the playground);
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

/** A page of the site built from the slide template that is not one of the lesson's slides. */
export interface ExtraPage {
  /** Its folder from the site's root, e.g. `playground` (served at `playground/`). */
  readonly folder: string;
  /** Its module, from the project's root. */
  readonly script: string;
  /** Its prose, in the slide-text format, from the project's root. */
  readonly text: string;
  readonly title: { pt: string; en: string };
  readonly summary: { pt: string; en: string };
  /** What the header says in place of the slide's part and number. */
  readonly where: { pt: string; en: string };
  /** A class for the body besides `slide-page`. */
  readonly bodyClass?: string;
}

/** The fields of the template (vite-plugins/slide.html) a page fills. */
interface PageFields {
  readonly title: { pt: string; en: string };
  readonly summary: { pt: string; en: string };
  readonly where: string;
  readonly text: { pt: string; en: string };
  readonly script: string;
  /** The title page, relative to this page. */
  readonly home: string;
  readonly htmlAttributes: string;
  readonly bodyAttributes: Record<string, string>;
  readonly nav: string;
}

function renderPage(fields: PageFields): string {
  const body = Object.entries(fields.bodyAttributes)
    .map(([name, value]) => `\n    ${name}="${escapeHtml(value)}"`)
    .join('');
  return readFileSync(TEMPLATE, 'utf8')
    .replaceAll(' %HTML_ATTRIBUTES%', fields.htmlAttributes)
    .replaceAll(' %BODY_ATTRIBUTES%', `${body}\n  `)
    .replaceAll('%HOME%', fields.home)
    .replaceAll('%SCRIPT%', fields.script)
    .replaceAll('%TITLE_TEXT_PT%', escapeHtml(fields.title.pt))
    .replaceAll('%DESCRIPTION%', escapeHtml(fields.summary.pt))
    .replaceAll('%TITLE%', bilingual(fields.title))
    .replaceAll('%WHERE%', fields.where)
    .replaceAll('    <!-- %NAV% -->\n', fields.nav)
    .replaceAll('%TEXT%', bilingualBlock(fields.text));
}

function slidePage(root: string, slide: Slide, index: number): string {
  const part = parts.find((p) => p.id === slide.part);
  const previous = slides[index - 1];
  const next = slides[index + 1];
  const link = (target: Slide, rel: 'prev' | 'next', label: { pt: string; en: string }) =>
    `<a rel="${rel}" href="../${target.slug}/"><span class="nav-direction">${bilingual(label)}</span>` +
    `<span class="nav-title">${bilingual(target.title)}</span></a>`;
  const links = [
    previous ? link(previous, 'prev', { pt: '← Anterior', en: '← Previous' }) : '<span></span>',
    next ? link(next, 'next', { pt: 'Próximo →', en: 'Next →' }) : '<span></span>',
  ].join('');
  return renderPage({
    title: slide.title,
    summary: slide.summary,
    where: bilingual({
      pt: `${part?.title.pt ?? ''} · Slide ${index + 1} de ${slides.length}`,
      en: `${part?.title.en ?? ''} · Slide ${index + 1} of ${slides.length}`,
    }),
    text: readSlideText(resolve(root, 'src/slides', slide.slug, 'text.md')),
    script: `src/slides/${slide.slug}/main.ts`,
    home: '../../',
    htmlAttributes: ' data-slide',
    bodyAttributes: {
      class: 'slide-page',
      'data-slug': slide.slug,
      'data-number': String(index + 1),
      'data-total': String(slides.length),
      'data-first': `../${slides[0]?.slug ?? slide.slug}/`,
      'data-last': `../${slides[slides.length - 1]?.slug ?? slide.slug}/`,
      'data-title-pt': slide.title.pt,
      'data-title-en': slide.title.en,
    },
    nav: `    <nav class="slide-nav" aria-label="Slides">${links}</nav>\n`,
  });
}

function extraPage(root: string, page: ExtraPage): string {
  return renderPage({
    title: page.title,
    summary: page.summary,
    where: bilingual(page.where),
    text: readSlideText(resolve(root, page.text)),
    script: page.script,
    home: '../'.repeat(page.folder.split('/').length),
    htmlAttributes: '',
    bodyAttributes: {
      class: page.bodyClass ? `slide-page ${page.bodyClass}` : 'slide-page',
      'data-title-pt': page.title.pt,
      'data-title-en': page.title.en,
    },
    nav: '',
  });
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

export function slidePages(root: string, extraPages: readonly ExtraPage[] = []): Plugin {
  const pages = [
    ...slides.map((slide, i) => ({
      path: slidePath(slide.slug),
      html: () => slidePage(root, slide, i),
    })),
    ...extraPages.map((page) => ({ path: `${page.folder}/`, html: () => extraPage(root, page) })),
  ];
  const ids = new Map(pages.map((page) => [resolve(root, page.path, 'index.html'), page]));
  const byUrl = new Map(pages.map((page) => [`/${page.path}`, page]));

  return {
    name: 'slide-pages',
    config() {
      const input: Record<string, string> = { index: resolve(root, 'index.html') };
      for (const [id, page] of ids) input[page.path.replace(/\/$/, '')] = id;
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
      return ids.get(id)?.html() ?? null;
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
        const page = byUrl.get(slash ? local : `${local}/`);
        if (page === undefined) return next();
        if (!slash) {
          // As a static host would: the page's relative links need the trailing slash.
          const query = (req.url ?? '').slice(url.length);
          res.statusCode = 301;
          res.setHeader('Location', `${url}/${query}`);
          res.end();
          return;
        }
        server
          .transformIndexHtml(url, page.html())
          .then((html) => {
            res.setHeader('Content-Type', 'text/html; charset=utf-8');
            res.end(html);
          })
          .catch(next);
      });
    },
  };
}
