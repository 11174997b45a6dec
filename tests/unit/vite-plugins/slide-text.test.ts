import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import {
  parseSlideText,
  readSlideText,
  renderMath,
  SlideTextError,
} from '../../../vite-plugins/slide-text';

/** A file whose English section is `en` (one line per array item) and whose pt section is simple. */
function en(...lines: string[]): string {
  return parseSlideText(['::: pt', 'Olá.', '', '::: en', ...lines].join('\n'), 'text.md').en;
}

/** The error that converting `source` throws. */
function failure(source: string): SlideTextError {
  try {
    parseSlideText(source, 'slides/x/text.md');
  } catch (error) {
    if (error instanceof SlideTextError) return error;
    throw error;
  }
  throw new Error('expected a SlideTextError');
}

describe('readSlideText', () => {
  it('converts a file once while it is unchanged, again when it changes, and names it in errors', () => {
    const folder = mkdtempSync(join(tmpdir(), 'slide-text-'));
    try {
      const file = join(folder, 'text.md');
      writeFileSync(file, '::: pt\nOlá, $x$.\n::: en\nHello, $x$.\n');
      const first = readSlideText(file);
      expect(first.en).toContain('katex');
      expect(readSlideText(file)).toBe(first);
      writeFileSync(file, '::: pt\nOi.\n::: en\nHi.\n');
      expect(readSlideText(file)).toEqual({ pt: '<p>Oi.</p>', en: '<p>Hi.</p>' });
      writeFileSync(file, '::: pt\nOi.\n');
      expect(() => readSlideText(file, 'slides/x/text.md')).toThrow(/slides\/x\/text\.md/);
    } finally {
      rmSync(folder, { recursive: true });
    }
  });
});

describe('sections', () => {
  it('gives both languages, in either order', () => {
    expect(parseSlideText('::: en\nHello.\n\n::: pt\nOlá.\n', 'a.md')).toEqual({
      pt: '<p>Olá.</p>',
      en: '<p>Hello.</p>',
    });
    expect(parseSlideText('\n::: pt\nOlá.\n::: en\nHello.', 'a.md').en).toBe('<p>Hello.</p>');
  });

  it('rejects a missing, duplicated or unknown section, and text outside the sections', () => {
    const missing = failure('::: pt\nOlá.\n');
    expect(missing.message).toContain('slides/x/text.md');
    expect(missing.message).toContain('::: en');
    expect(missing.lang).toBe('en');

    const twice = failure('::: pt\nOlá.\n::: en\nHi.\n::: pt\nDe novo.\n');
    expect(twice.line).toBe(5);
    expect(twice.message).toMatch(/^slides\/x\/text\.md:5\b.*second "::: pt".*line 1/);

    expect(failure('::: fr\nSalut.\n').line).toBe(1);
    expect(failure('Intro.\n::: pt\nOlá.\n::: en\nHi.\n').message).toMatch(/:1\b.*outside/);
    expect(failure('::: pt\n\n::: en\nHi.\n').message).toMatch(/::: pt.*empty/);
  });
});

describe('blocks', () => {
  it('splits paragraphs at blank lines', () => {
    expect(en('One line', 'and the next.', '', 'Another paragraph.')).toBe(
      '<p>One line\nand the next.</p>\n<p>Another paragraph.</p>',
    );
  });

  it('writes bullet and numbered lists', () => {
    expect(en('Before:', '- one', '- two', '  continued', '', '- three')).toBe(
      '<p>Before:</p>\n<ul>\n<li>one</li>\n<li>two\ncontinued</li>\n<li>three</li>\n</ul>',
    );
    expect(en('1. first', '2. second')).toBe('<ol>\n<li>first</li>\n<li>second</li>\n</ol>');
    expect(en('3. third', '4. fourth')).toMatch(/^<ol start="3">/);
    expect(en('- a', '1. b')).toBe('<ul>\n<li>a</li>\n</ul>\n<ol>\n<li>b</li>\n</ol>');
  });

  it('writes a note as an aside, holding its own blocks', () => {
    expect(en('> note: Careful *here*.', '> - a point', 'After.')).toBe(
      '<aside class="note">\n<p>Careful <em>here</em>.</p>\n<ul>\n<li>a point</li>\n</ul>\n</aside>\n' +
        '<p>After.</p>',
    );
    expect(() => en('> a quote')).toThrow(/only "> note:"/);
  });

  it('rejects what it does not know instead of guessing', () => {
    expect(() => en('# Title')).toThrow(/headings/);
    expect(() => en('- a', '  - nested')).toThrow(/nest/);
    expect(en('\\# not a heading, 1\\. not a list')).toBe('<p># not a heading, 1. not a list</p>');
  });
});

describe('inline markup', () => {
  it('writes bold, emphasis and code', () => {
    expect(en('Some **bold**, *emphasis*, ***both*** and `x * y`.')).toBe(
      '<p>Some <strong>bold</strong>, <em>emphasis</em>, <strong><em>both</em></strong> and ' +
        '<code>x * y</code>.</p>',
    );
    expect(en('2 * 3 * 4 and a\\*b')).toBe('<p>2 * 3 * 4 and a*b</p>');
    expect(en('``a ` b``')).toBe('<p><code>a ` b</code></p>');
    expect(() => en('an *unclosed emphasis')).toThrow(/text\.md:5 \[::: en\]: unclosed \*/);
  });

  it('writes links with http(s) or relative URLs only', () => {
    expect(en('[Wikipedia](https://en.wikipedia.org/wiki/Quaternion?a=1&b=2)')).toBe(
      '<p><a href="https://en.wikipedia.org/wiki/Quaternion?a=1&amp;b=2">Wikipedia</a></p>',
    );
    expect(en('[next](../gimbal-lock/) and [*here*](./x.html)')).toBe(
      '<p><a href="../gimbal-lock/">next</a> and <a href="./x.html"><em>here</em></a></p>',
    );
    expect(en('an interval [0, 1] is not a link')).toBe('<p>an interval [0, 1] is not a link</p>');
    for (const url of ['javascript:alert(1)', 'data:text/html,x', '//evil.example', '/abs']) {
      expect(() => en(`[click](${url})`)).toThrow(/text\.md:5 \[::: en\]: link URL/);
    }
  });

  it('escapes all text, so the only markup is the converter’s', () => {
    expect(en('<script>alert(1)</script> & `<b title="&">&</b>`')).toBe(
      '<p>&lt;script&gt;alert(1)&lt;/script&gt; &amp; <code>&lt;b title=&quot;&amp;&quot;&gt;&amp;&lt;/b&gt;</code></p>',
    );
    const html = en('[<img src=x>](https://a.example/"onmouseover=x)');
    expect(html).not.toContain('<img');
    expect(html).toContain('href="https://a.example/&quot;onmouseover=x"');
  });
});

describe('quotes', () => {
  it('writes straight quotes in prose curly, as the rest of the site does', () => {
    expect(en(`The lecture's "Play" button ("Animar"), **slerp**'s, the airplanes' wings.`)).toBe(
      '<p>The lecture’s “Play” button (“Animar”), <strong>slerp</strong>’s, the airplanes’ wings.</p>',
    );
    expect(en('the axis "—" and "$a = b$", "**bold**" or **"bold"**, \'quoted\'.')).toMatch(
      /^<p>the axis “—” and “<span class="katex">.*<\/span>”, “<strong>bold<\/strong>” or <strong>“bold”<\/strong>, ‘quoted’\.<\/p>$/,
    );
    expect(en('"Once around,\nstraight ahead" and the\n"north pole"')).toBe(
      '<p>“Once around,\nstraight ahead” and the\n“north pole”</p>',
    );
  });

  it('leaves code and math as they are, and a backslash keeps a quote straight', () => {
    expect(en(`\`"x" + 'y'\` and $v'$ and \\"this\\"`)).toMatch(
      /^<p><code>&quot;x&quot; \+ &#39;y&#39;<\/code> and <span class="katex">.*<\/span> and &quot;this&quot;<\/p>$/,
    );
  });
});

describe('math', () => {
  it('typesets inline and display math with KaTeX', () => {
    const inline = en('A rotation $R(\\theta)$ in text.');
    expect(inline).toMatch(/^<p>A rotation <span class="katex">/);
    expect(inline).not.toContain('katex-display');
    // MathML for screen readers, the visual HTML hidden from them; the TeX only as MathML's annotation.
    expect(inline).toContain('<math xmlns="http://www.w3.org/1998/Math/MathML">');
    expect(inline).toContain('class="katex-html" aria-hidden="true"');
    expect(inline.replace(/<annotation[^]*?<\/annotation>/g, '')).not.toContain('\\theta');

    const display = en('$$', 'q = w + xi + yj + zk', '$$');
    expect(display).toMatch(/^<span class="katex-display">/);
    expect(display).toBe(renderMath('\nq = w + xi + yj + zk\n', true));

    // Display math may span lines that would otherwise be list items or blank lines.
    expect(en('$$\\begin{aligned}', '- x &= 1 \\\\', '', '> y &= 2', '\\end{aligned}$$')).toMatch(
      /^<span class="katex-display">/,
    );
    expect(en('so $$x$$ inline')).toMatch(/^<p>so <span class="katex-display">/);
  });

  it('keeps the punctuation after a short inline formula on its line, not after a long one', () => {
    expect(en('Turn by $\\theta$. Then $q$, $p$).')).toBe(
      `<p>Turn by <span class="no-break">${renderMath('\\theta', false)}.</span> Then ` +
        `<span class="no-break">${renderMath('q', false)},</span> ` +
        `<span class="no-break">${renderMath('p', false)}).</span></p>`,
    );
    expect(en('Spaced $q$ . out')).toBe(`<p>Spaced ${renderMath('q', false)} . out</p>`);
    expect(en('six conditions ($R R^T = I$). Then')).toBe(
      `<p>six conditions <span class="no-break">(${renderMath('R R^T = I', false)}).</span> Then</p>`,
    );
    const long = 'q = \\cos\\tfrac{\\theta}{2} + \\sin\\tfrac{\\theta}{2}\\,\\mathbf{u}';
    expect(en(`So $${long}$.`)).not.toContain('no-break');
    expect(en('$$x$$.')).not.toContain('no-break');
  });

  it('reports a bad formula with the file, the language and the line', () => {
    const source = ['::: pt', 'Olá.', '', '::: en', 'Fine $x$.', '', 'Bad $\\frac{$ here.'];
    const error = failure(source.join('\n'));
    expect(error.file).toBe('slides/x/text.md');
    expect(error.lang).toBe('en');
    expect(error.line).toBe(7);
    expect(error.message).toMatch(/^slides\/x\/text\.md:7 \[::: en\]: KaTeX parse error/);

    const multiline = failure(['::: en', 'Hi.', '::: pt', '$$', 'a +', '\\nope', '$$'].join('\n'));
    expect(multiline.lang).toBe('pt');
    expect(multiline.line).toBe(6);
    expect(multiline.message).toContain('Undefined control sequence: \\nope');

    expect(() => en('a $x + 1')).toThrow(/:5 \[::: en\]: unclosed \$ formula/);
    const unclosed = failure('::: pt\nOlá.\n::: en\n- item with a $x + 1');
    expect([unclosed.line, unclosed.column]).toEqual([4, 15]);
  });

  it('keeps \\$ as a dollar sign, outside math and inside it', () => {
    expect(en('It costs \\$5, not \\$6.')).toBe('<p>It costs $5, not $6.</p>');
    expect(en('$\\$5$')).toBe(`<p>${renderMath('\\$5', false)}</p>`);
  });
});
