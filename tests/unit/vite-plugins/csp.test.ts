import { describe, expect, it } from 'vitest';
import {
  CONTENT_SECURITY_POLICY,
  contentSecurityPolicy,
  policyFor,
} from '../../../vite-plugins/csp';

type Handler = (html: string, context: { path: string }) => string;

function handler(): Handler {
  const hook = contentSecurityPolicy().transformIndexHtml as { handler: Handler };
  return hook.handler;
}

describe('the Content-Security-Policy of the built pages', () => {
  it('lets scripts come from the site only, with no eval and no inline script', () => {
    const directives = new Map(
      CONTENT_SECURITY_POLICY.split(';').map((part) => {
        const [name = '', ...values] = part.trim().split(/\s+/);
        return [name, values];
      }),
    );
    expect(directives.get('script-src')).toEqual(["'self'"]);
    expect(directives.get('style-src')).toEqual(["'self'"]);
    expect(directives.get('object-src')).toEqual(["'none'"]);
    expect(CONTENT_SECURITY_POLICY).not.toContain('unsafe-eval');
    expect(CONTENT_SECURITY_POLICY).not.toContain('*');
  });

  it('goes right after the charset, before every script, and skips the test harness', () => {
    const page = '<html><head>\n    <meta charset="utf-8" />\n    <script src="/boot.js"></script>';
    const out = handler()(page, { path: '/slides/arcball/index.html' });
    const meta = out.indexOf('http-equiv="Content-Security-Policy"');
    expect(meta).toBeGreaterThan(out.indexOf('charset'));
    expect(meta).toBeLessThan(out.indexOf('<script'));
    expect(handler()(page, { path: '/tests/e2e/harness/gl.html' })).toBe(page);
    expect(handler()('<head><script></script>', { path: '/x.html' })).toMatch(
      /^<head>\n {4}<meta http-equiv/,
    );
  });

  it('allows inline style elements on the exercise page only, and never inline scripts', () => {
    expect(policyFor('/slides/exercise/index.html')).toContain("style-src 'self' 'unsafe-inline'");
    expect(policyFor('/slides/exercise/index.html')).toContain("script-src 'self';");
    expect(policyFor('/slides/arcball/index.html')).toBe(CONTENT_SECURITY_POLICY);
  });
});
