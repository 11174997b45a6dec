import { describe, expect, it } from 'vitest';
import { escapeHtml, tableOfContents } from '../../../vite-plugins/slide-pages';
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
