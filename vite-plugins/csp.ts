/**
 * The Content-Security-Policy every page of the built site carries, as a `<meta http-equiv>` at
 * the top of its head (before any script, so it governs them all). Scripts and style sheets come
 * from the site itself only: no inline script, no `eval`, no plug-ins, no other origin. Inline
 * `style` attributes are allowed (`style-src-attr`), because KaTeX's typeset formulas size their
 * struts with them; `<style>` elements and style sheets still come from the site only.
 *
 * A `<meta>` policy cannot say who may frame the page (`frame-ancestors`) nor report violations;
 * the README lists the headers a host sends for those. The dev server gets no policy: Vite's hot
 * reload injects `<style>` elements.
 */
import type { Plugin } from 'vite';

export const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self'",
  "style-src 'self'",
  "style-src-attr 'unsafe-inline'",
  "img-src 'self' data: blob:",
  // Vite inlines the smallest KaTeX fonts (under 4 KB) into the CSS as data: URLs.
  "font-src 'self' data:",
  "connect-src 'self'",
  "worker-src 'self'",
  "manifest-src 'self'",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
].join('; ');

/**
 * Pages whose `<style>` elements are made at run time, and that therefore also allow inline style
 * elements: the exercise's code editor (CodeMirror 6 writes its theme into a `<style>`; a nonce
 * cannot be given in a static page). Scripts stay 'self' there too.
 */
const INLINE_STYLE_PAGES = ['slides/exercise/'];

/** The policy of one page, by its path in the site (`slides/exercise/index.html`). */
export function policyFor(path: string): string {
  const inlineStyles = INLINE_STYLE_PAGES.some((page) => path.replace(/^\//, '').startsWith(page));
  return inlineStyles
    ? CONTENT_SECURITY_POLICY.replace("style-src 'self'", "style-src 'self' 'unsafe-inline'")
    : CONTENT_SECURITY_POLICY;
}

/** Adds the policy to the site's pages in the build; the test harness pages are left alone. */
export function contentSecurityPolicy(): Plugin {
  return {
    name: 'content-security-policy',
    apply: 'build',
    transformIndexHtml: {
      order: 'post',
      handler(html, context) {
        if (context.path.includes('/tests/')) return html;
        const meta = `<meta http-equiv="Content-Security-Policy" content="${policyFor(context.path)}" />`;
        // Right after the charset, which must come first; before every script either way.
        const charset = /<meta charset="[^"]*"\s*\/?>/i.exec(html);
        if (!charset) return html.replace(/<head>/i, `<head>\n    ${meta}`);
        const end = charset.index + charset[0].length;
        return `${html.slice(0, end)}\n    ${meta}${html.slice(end)}`;
      },
    },
  };
}
