/**
 * Slide 32, the exercise: the student's shader is graded on the GPU, its mistakes named, its errors
 * shown at their line as text, oversize and unbounded sources refused, the work kept across a
 * reload and in a link, the reset confirmed in the page, and a lost context recovered.
 */
import { expect, test, type Page } from '@playwright/test';
import {
  sandwichSource,
  solution100Source,
  solutionSource,
  starterSource,
} from '../../src/slides/exercise/sources';
import { openWatched, watchConsole } from './console';
import { distinctColours } from './pixels';

const PAGE = './slides/exercise/';
const solution = solutionSource('en');

async function open(page: Page, query = ''): Promise<string[]> {
  const problems = await openWatched(page, `${PAGE}${query}`);
  await expect(page.locator('.exercise-editor .cm-content')).toBeVisible();
  return problems;
}

/** Replaces the editor's text as a paste would (one input, not thousands of keys). */
async function setSource(page: Page, source: string): Promise<void> {
  await page.locator('.exercise-editor .cm-content').click();
  await page.keyboard.press('ControlOrMeta+a');
  await page.keyboard.insertText(source);
}

const verdict = (page: Page) => page.locator('.exercise-verdict');
const mistake = (page: Page) => page.locator('.exercise-mistake');

test('the reference, the sandwich and a GLSL ES 1.00 shader pass; the starter is told it ignores the uniform', async ({
  page,
}) => {
  const problems = await open(page, '?lang=en');
  await expect(verdict(page)).toContainText('Fail');
  await expect(mistake(page)).toHaveAttribute('data-mistake', 'ignores-uniform');
  for (const [name, source, version] of [
    ['cross form', solution, 'GLSL ES 3.00'],
    ['sandwich', sandwichSource('pt'), 'GLSL ES 3.00'],
    ['ES 1.00', solution100Source('en'), 'GLSL ES 1.00'],
  ] as const) {
    await setSource(page, source);
    await expect(page.locator('.exercise-status'), name).toContainText(version);
    await expect(verdict(page), name).toHaveText('✓ Pass: 245 of 245 cases right.');
    await expect(mistake(page)).toHaveCount(0);
  }
  await expect(page.locator('.exercise-poses .good')).toHaveCount(5);
  await expect
    .poll(() => distinctColours(page, page.locator('.student-canvas')))
    .toBeGreaterThan(12);
  expect(problems).toEqual([]);
});

test('each typical mistake fails with its diagnosis', async ({ page }) => {
  await open(page, '?lang=en');
  const sandwich = sandwichSource('en');
  const bad: [string, string][] = [
    [
      'inverse',
      sandwich.replace(
        'hamilton(hamilton(q, vec4(v, 0.0)), inverse)',
        'hamilton(hamilton(inverse, vec4(v, 0.0)), q)',
      ),
    ],
    [
      'no-conjugate',
      sandwich.replace(
        'hamilton(hamilton(q, vec4(v, 0.0)), inverse)',
        'hamilton(hamilton(q, vec4(v, 0.0)), q)',
      ),
    ],
    ['scalar-first', solution.replace('q = normalize(q);', 'q = normalize(q.yzwx);')],
    ['no-factor-2', solution.replace('vec3 t = 2.0 * cross', 'vec3 t = cross')],
    ['not-normalized', solution.replace('q = normalize(q);', '')],
    [
      'ignores-uniform',
      solution.replace(
        'rotate(u_rotation, a_position',
        'rotate(vec4(0.0, 0.0, 0.0, 1.0), a_position',
      ),
    ],
  ];
  for (const [name, source] of bad) {
    expect(source, name).not.toBe(solution);
    await setSource(page, source);
    await expect(mistake(page), name).toHaveAttribute('data-mistake', name);
    await expect(verdict(page), name).toContainText('✗ Fail');
    if (name === 'no-conjugate')
      await expect(mistake(page)).toContainText('q p q is not a rotation');
  }
  // The worst case is spelled out.
  await expect(page.locator('.exercise-worst')).toContainText('gl_Position got');
});

test('a syntax error shows at its line and keeps the last good shader; markup in a message stays text', async ({
  page,
}) => {
  const problems = await open(page, '?lang=en');
  await setSource(page, solution);
  await expect(verdict(page)).toContainText('Pass');
  const lines = solution.split('\n');
  const at = lines.findIndex((l) => l.includes('vec3 t = 2.0')) + 1;
  await setSource(
    page,
    solution.replace('vec3 t = 2.0 * cross(q.xyz, v);', 'vec3 t = 2.0 * cross(q.xyz, v)'),
  );
  const status = page.locator('.exercise-status');
  await expect(status).toContainText('Compile error');
  // At the line missing its ';', in the page's words, the driver's (one line later) beside them.
  await expect(status.locator('li').first()).toHaveText(
    `Line ${at}: Is a ‘;’ missing at the end of this line? The compiler only stumbled after it, on ‘return’ at the start of line ${at + 1}. (the driver said: ERROR: 0:${at + 1}: 'return' : syntax error)`,
  );
  await expect(page.locator('.exercise-editor .cm-lintRange-error').first()).toBeVisible();
  // The last good shader still draws.
  await expect(page.locator('.exercise-view-state')).toBeHidden();
  await expect
    .poll(() => distinctColours(page, page.locator('.student-canvas')))
    .toBeGreaterThan(12);

  // A message quoting the source's markup shows it as text, and no element is made of it.
  await setSource(
    page,
    `#version <img src=x onerror="window.hacked=1">\n${solution.split('\n').slice(1).join('\n')}`,
  );
  await expect(status.locator('li').first()).toContainText(
    '#version <img src=x onerror="window.hacked=1">',
  );
  await expect(page.locator('.exercise-work img')).toHaveCount(0);
  expect(
    await page.evaluate(() => (window as unknown as { hacked?: number }).hacked),
  ).toBeUndefined();
  expect(problems).toEqual([]);
});

test('an oversize source and an unbounded loop are refused before compiling', async ({ page }) => {
  await open(page, '?lang=en');
  const status = page.locator('.exercise-status');
  await setSource(page, `${solution}\n// ${'x'.repeat(21 * 1024)}\n`);
  await expect(status).toContainText('Refused before compiling');
  await expect(status).toContainText('the limit is 20.0 KB');
  await setSource(
    page,
    solution.replace('q = normalize(q);', 'q = normalize(q);\n  while (q.w > 2.0) { q *= 0.5; }'),
  );
  await expect(status).toContainText('“while” loops are not accepted');
  await expect(page.locator('.exercise-grade')).toContainText('Not graded.');
  // Tab indents inside the editor; Escape then Tab leaves it (CodeMirror's convention).
  const content = page.locator('.exercise-editor .cm-content');
  await content.press('Tab');
  await expect(content).toBeFocused();
  await page.keyboard.press('Escape');
  await page.keyboard.press('Tab');
  await expect(content).not.toBeFocused();
});

test('the work survives a reload and travels in a link; a bad link gives a notice; reset asks first', async ({
  page,
  browser,
}) => {
  await open(page, '?lang=en');
  await setSource(page, solution);
  await expect(verdict(page)).toContainText('Pass');
  await expect.poll(() => new URL(page.url()).searchParams.get('src') ?? '').not.toBe('');
  const link = page.url();
  await page.reload();
  await expect(verdict(page)).toContainText('Pass');
  await expect(page.locator('.exercise-editor .cm-content')).toContainText('q = normalize(q);');

  // A fresh browser (no localStorage) opens the link to the same shader.
  const other = await browser.newContext();
  const second = await other.newPage();
  const problems = watchConsole(second);
  await second.goto(link);
  await expect(verdict(second)).toContainText('Pass');
  await second.goto(`${PAGE}?lang=en&src=AAAA_broken`);
  await expect(second.locator('.url-notice')).toContainText('The shader in the link is corrupted');
  await expect(second.locator('.exercise-status')).toContainText('Compiled');
  expect(problems).toEqual([]);
  await other.close();

  // Reset asks in the page; Cancel keeps the work, Yes puts the starter back.
  const reset = page.getByRole('button', { name: 'Reset to starter…' });
  await reset.click();
  const confirm = page.locator('.exercise-confirm');
  await expect(confirm).toContainText('Replace your shader with the starter?');
  await expect(confirm.getByRole('button', { name: 'Cancel' })).toBeFocused();
  await page.keyboard.press('Escape');
  await expect(confirm).toBeHidden();
  await expect(reset).toBeFocused();
  await expect(verdict(page)).toContainText('Pass');
  await reset.click();
  await confirm.getByRole('button', { name: 'Yes, reset' }).click();
  await expect(mistake(page)).toHaveAttribute('data-mistake', 'ignores-uniform');
  await expect(page.locator('.exercise-editor .cm-content')).toContainText('TODO');
  expect(starterSource('en')).toContain('TODO');
});

test('a context lost right after a new shader is blamed on it; the view recovers with the one before', async ({
  page,
}) => {
  const problems = await open(page, '?lang=en');
  await setSource(page, solution);
  await expect(verdict(page)).toContainText('Pass');
  // As a hanging shader would: the context goes at once.
  await page.evaluate(() => {
    const canvas = document.querySelector<HTMLCanvasElement>('.student-canvas');
    canvas?.getContext('webgl2')?.getExtension('WEBGL_lose_context')?.loseContext();
  });
  const state = page.locator('.exercise-view-state');
  await expect(state).toContainText('It was set aside until you edit');
  await expect(state).toContainText('back after the WebGL context was lost');
  await expect(page.locator('.exercise-status')).toContainText('Set aside');
  // The starter (the shader before) draws again; an edit tries the set-aside shader anew.
  await expect
    .poll(() => distinctColours(page, page.locator('.student-canvas')))
    .toBeGreaterThan(12);
  await page.locator('.exercise-editor .cm-content').click();
  await page.keyboard.press('ControlOrMeta+End');
  await page.keyboard.insertText('\n');
  await expect(verdict(page)).toContainText('Pass');
  expect(problems).toEqual([]);
});
