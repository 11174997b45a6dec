/**
 * The Content-Security-Policy of the built pages: present on every page, strict, and enforced; and
 * markup arriving through the address is shown as text, never run or parsed.
 */
import { expect, test } from '@playwright/test';
import { slides, slidePath } from '../../src/slides/manifest';
import { reportCspViolations, watchConsole } from './console';

const PAGES = ['./', './playground/', ...slides.map((slide) => `./${slidePath(slide.slug)}`)];

test('every page carries the strict policy before any script', async ({ request }) => {
  for (const page of PAGES) {
    const html = await (await request.get(page)).text();
    const meta = /<meta http-equiv="Content-Security-Policy" content="([^"]+)"/.exec(html);
    expect(meta, page).not.toBeNull();
    const policy = meta?.[1] ?? '';
    expect(policy, page).toContain("script-src 'self'");
    expect(policy, page).toContain("object-src 'none'");
    expect(policy, page).not.toMatch(/unsafe-eval|script-src[^;]*unsafe-inline|\*/);
    // Only the exercise's editor makes <style> elements at run time.
    if (!page.includes('exercise'))
      expect(policy, page).not.toMatch(/style-src [^;]*unsafe-inline/);
    expect(html.indexOf('Content-Security-Policy'), page).toBeLessThan(html.indexOf('<script'));
  }
});

test('the policy is enforced: an injected inline script does not run, and is reported', async ({
  page,
}) => {
  const problems = watchConsole(page);
  await reportCspViolations(page);
  await page.goto(`./${slidePath('arcball')}`);
  await expect(page.locator('.stage-canvas')).toBeVisible();
  const ran = await page.evaluate(async () => {
    const script = document.createElement('script');
    script.textContent = 'window.__injected = true';
    document.head.append(script);
    await new Promise((resolve) => setTimeout(resolve, 50));
    return (window as { __injected?: boolean }).__injected === true;
  });
  expect(ran).toBe(false);
  await expect.poll(() => problems.join('\n')).toContain('CSP violation: script-src-elem');
});

test('markup in the address shows as text in the notice, and no element is made of it', async ({
  page,
}) => {
  const problems = watchConsole(page);
  await reportCspViolations(page);
  const markup = '<img src=x onerror="window.__pwned=1">';
  await page.goto(
    `./${slidePath('quaternion-product')}?${encodeURIComponent(markup)}=1&p=${encodeURIComponent(markup)}`,
  );
  await expect(page.locator('.url-notice')).toBeVisible();
  await expect(page.locator('.url-notice')).toContainText('<img');
  await expect(page.locator('main img, .url-notice img')).toHaveCount(0);
  expect(await page.evaluate(() => (window as { __pwned?: number }).__pwned)).toBeUndefined();
  expect(problems).toEqual([]);
});

test('markup pasted in a field or dropped as a file shows as text, and no element is made of it', async ({
  page,
}) => {
  const problems = watchConsole(page);
  await reportCspViolations(page);
  const markup = '<img src=x onerror="window.__pwned=1">';
  const pwned = () => page.evaluate(() => (window as { __pwned?: number }).__pwned);

  await page.goto(`./${slidePath('representations')}?lang=en`);
  const box = page.locator('.paste-box');
  await box.fill(`${markup} 1 2 3`);
  await page.getByRole('button', { name: 'Read' }).click();
  await expect(box).toHaveAttribute('aria-invalid', 'true');
  await expect(page.locator('.paste-result')).not.toBeEmpty();
  await expect(page.locator('main img')).toHaveCount(0);
  expect(await pwned()).toBeUndefined();

  await page.goto(`./${slidePath('arcball')}?lang=en`);
  await expect(page.locator('.stage-canvas')).toBeVisible();
  await page.locator('.stage-canvas').evaluate((canvas, markup) => {
    const data = new DataTransfer();
    const text = `# ${markup}\nv 0 0 0\nv 1 0 0\n${markup}\nf 1 2 9\n`;
    data.items.add(new File([text], `${markup}.obj`, { type: 'text/plain' }));
    for (const type of ['dragenter', 'dragover', 'drop'])
      canvas.dispatchEvent(
        new DragEvent(type, { dataTransfer: data, bubbles: true, cancelable: true }),
      );
  }, markup);
  await expect(page.locator('.obj-status')).toContainText('<img');
  await expect(page.locator('main img')).toHaveCount(0);
  expect(await pwned()).toBeUndefined();
  expect(problems).toEqual([]);
});
