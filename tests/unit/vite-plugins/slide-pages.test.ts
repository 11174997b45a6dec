import { mkdirSync, mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import {
  escapeHtml,
  pageSheet,
  pageSheets,
  tableOfContents,
  withPageSheet,
} from '../../../vite-plugins/slide-pages';
import { parts, slidePath, slides } from '../../../src/slides/manifest';

describe('the slide manifest', () => {
  it('has unique kebab-case slugs that belong to known parts', () => {
    const slugs = slides.map((s) => s.slug);
    expect(new Set(slugs).size).toBe(slugs.length);
    for (const slide of slides) {
      expect(slide.slug).toMatch(/^[a-z0-9]+(-[a-z0-9]+)*$/);
      expect(parts.map((p) => p.id)).toContain(slide.part);
      expect(slide.title.pt.trim()).not.toBe('');
      expect(slide.title.en.trim()).not.toBe('');
    }
    expect(slidePath('gimbal-lock')).toBe('slides/gimbal-lock/');
  });
});

describe('the table of contents', () => {
  it('lists every part, and every slide as a relative link', () => {
    const html = tableOfContents();
    for (const part of parts) expect(html).toContain(escapeHtml(part.title.pt));
    expect(html.match(/<a /g)?.length ?? 0).toBe(slides.length);
    for (const slide of slides) expect(html).toContain(`href="./${slidePath(slide.slug)}"`);
  });

  it('raises the exponents of summaries (e^{iφ}), so no raw TeX shows', () => {
    const html = tableOfContents();
    expect(html).toContain('e<sup>iφ</sup> = cos φ + i sin φ');
    expect(html).not.toContain('^{');
  });

  it('escapes text, so a title is never markup', () => {
    expect(escapeHtml(`<img src=x onerror="alert('x')">&`)).toBe(
      '&#60;img src=x onerror=&#34;alert(&#39;x&#39;)&#34;&#62;&#38;',
    );
  });
});

describe('the style sheets of a page', () => {
  /** A tree of files under a fresh folder: `{ 'src/a.ts': '…' }`. */
  function tree(files: Record<string, string>): string {
    const root = mkdtempSync(join(tmpdir(), 'sheets-'));
    for (const [path, text] of Object.entries(files)) {
      mkdirSync(dirname(join(root, path)), { recursive: true });
      writeFileSync(join(root, path), text);
    }
    return root;
  }

  it("links the sheet beside each imported module, after what it imports, then the entry folder's style.css", () => {
    const root = tree({
      'src/slides/s/main.ts':
        "import { a } from '../../ui/a';\nimport './b.ts';\nimport('../../ui/late');",
      'src/slides/s/b.ts': "import type { T } from '../../ui/c';",
      'src/slides/s/style.css': '.s {}',
      'src/ui/a.ts': "export { c } from './c';",
      'src/ui/a.css': '.a {}',
      'src/ui/c.ts': '',
      'src/ui/c.css': '.c {}',
      'src/ui/late.ts': '',
      'src/ui/late.css': '.late {}',
      'src/ui/unused.css': '.unused {}',
    });
    expect(pageSheets(root, resolve(root, 'src/slides/s/main.ts'))).toEqual([
      'src/ui/c.css',
      'src/ui/a.css',
      'src/ui/late.css',
      'src/slides/s/style.css',
    ]);
    expect(pageSheet(root, 'src/slides/s/main.ts')).toBe(
      "@import '/src/ui/site.css';\n@import '/src/ui/c.css';\n@import '/src/ui/a.css';\n" +
        "@import '/src/ui/late.css';\n@import '/src/slides/s/style.css';\n",
    );
  });

  it('has only the shared sheet for a page whose modules have none', () => {
    const root = tree({ 'src/x/main.ts': "import './y';", 'src/x/y.ts': '' });
    expect(pageSheets(root, resolve(root, 'src/x/main.ts'))).toEqual([]);
    expect(pageSheet(root, 'src/x/main.ts')).toBe("@import '/src/ui/site.css';\n");
  });

  it("replaces the shared sheet's link by the page sheet of the module script", () => {
    const html =
      '<head><link rel="stylesheet" href="/src/ui/site.css" /></head>' +
      '<body><script type="module" src="/src/slides/s/main.ts"></script></body>';
    expect(withPageSheet(html)).toBe(
      '<head><link rel="stylesheet" href="/src/slides/s/main.page.css" /></head>' +
        '<body><script type="module" src="/src/slides/s/main.ts"></script></body>',
    );
    const plain = '<head><link rel="stylesheet" href="/src/ui/site.css" /></head>';
    expect(withPageSheet(plain)).toBe(plain);
  });
});
