/**
 * Build-time converter for a slide's prose: one Markdown-like file holds both languages, and
 * `readSlideText` gives `{ pt, en }` as HTML strings (slide-pages.ts writes them into the page), with
 * every formula already typeset by KaTeX (the page ships KaTeX's CSS and fonts, never its JavaScript).
 *
 * The format, on purpose small and strict (anything it does not know is an error, not a guess):
 *
 *     ::: pt
 *     Um parágrafo com **negrito**, *ênfase*, `código`, [um link](https://…) e $q = w + xi$.
 *
 *     - item de lista
 *     1. item numerado
 *
 *     $$
 *     R(\theta) = …
 *     $$
 *
 *     > note: uma caixa à parte (`<aside class="note">`); continua nas linhas que começam com `>`.
 *
 *     ::: en
 *     …
 *
 * - `::: pt` and `::: en` each appear exactly once, in any order; outside them only blank lines.
 * - Blocks: paragraphs (separated by blank lines), `- ` lists, `1. ` lists (the first number is the
 *   start), `> note:` asides (which may hold paragraphs, lists and math). Lists do not nest.
 * - Inline: `**bold**`, `*emphasis*`, `` `code` ``, `<kbd>Shift</kbd>` (a key), `[text](url)` with an `http(s)://`, `./` or
 *   `../` URL, `$inline math$`, `$$display math$$` (which may span lines, blank ones included).
 *   Punctuation written right after a short inline formula (`$q$.`), and a "(" right before it,
 *   are kept on its line with it.
 * - A backslash before ASCII punctuation makes it literal: `\$`, `\*`, `\[`, `\\`, and `1\.` or
 *   `\-` at the start of a line that is not a list item. Inside math the TeX goes to KaTeX as is
 *   (so `\$` there is TeX's dollar sign and does not end the formula).
 * - Straight quotes in prose are written curly: `"…"` as “…” and `'` as ’ (‘ where it opens a word),
 *   as the rest of the site writes them; in code and math they stay as they are, and `\"` or `\'`
 *   keeps one straight.
 * - All text is HTML-escaped; the only markup in the output is what this converter writes.
 */
import { readFileSync } from 'node:fs';
import katex from 'katex';

export type Lang = 'pt' | 'en';
const LANGS: readonly Lang[] = ['pt', 'en'];

/** A conversion error, located in the source file (line and column are 1-based; the message
 * names the file, the line and the language section). */
export class SlideTextError extends Error {
  override readonly name = 'SlideTextError';

  constructor(
    readonly file: string,
    readonly line: number | undefined,
    readonly lang: Lang | undefined,
    readonly detail: string,
    readonly column?: number,
  ) {
    const where = line === undefined ? file : `${file}:${line}`;
    super(`${where}${lang ? ` [::: ${lang}]` : ''}: ${detail}`);
  }
}

/**
 * Typesets one formula with KaTeX, throwing KaTeX's own error on anything it does not accept. The
 * output carries MathML beside the HTML, so screen readers read the formula (KaTeX hides the
 * visual HTML from them).
 */
export function renderMath(tex: string, displayMode: boolean): string {
  return katex.renderToString(tex, {
    displayMode,
    throwOnError: true,
    output: 'htmlAndMathml',
    strict: 'error',
  });
}

function escapeHtml(text: string): string {
  return text.replace(/[&<>"']/g, (c) => ENTITIES[c] ?? c);
}
const ENTITIES: Record<string, string> = {
  '&': '&amp;',
  '<': '&lt;',
  '>': '&gt;',
  '"': '&quot;',
  "'": '&#39;',
};

/** A line of block content: its text after any stripped prefix, and where that text starts. */
interface Line {
  readonly text: string;
  readonly no: number;
  readonly col: number;
}

interface Context {
  readonly file: string;
  readonly lang: Lang;
}

const ASCII_PUNCTUATION = /^[!-/:-@[-`{-~]$/;
const BULLET = /^-(?: +|$)/;
const NUMBERED = /^(\d{1,9})\.(?: +|$)/;
const INDENTED_ITEM = /^\s+(?:-|\d{1,9}\.)(?:\s|$)/;
const HEADING = /^#{1,6}(?:\s|$)/;
const NOTE = /^> ?note:[ \t]*/;
const SECTION = /^:::(.*)$/;
/** Punctuation that follows a formula with no space, and the longest formula (TeX) it sticks to. */
const TRAILING = /^[.,;:!?)]+/;
const NO_BREAK_TEX = 30;

// ---------------------------------------------------------------------------------------------
// Sections

/** What `readSlideText` last made of each file, with the source it was made from. */
const converted = new Map<string, { source: string; text: { pt: string; en: string } }>();

/**
 * `parseSlideText` of a file, converted once while its source stays the same: the build asks for
 * every text at least twice (for its page, and for the classes KaTeX's style sheet keeps), the dev
 * server on every request for the page, and each conversion typesets all of the slide's formulas.
 * `name` is the file as errors name it.
 */
export function readSlideText(file: string, name = file): { pt: string; en: string } {
  const source = readFileSync(file, 'utf8');
  const known = converted.get(file);
  if (known?.source === source) return known.text;
  const text = parseSlideText(source, name);
  converted.set(file, { source, text });
  return text;
}

/** Converts a slide's prose file to HTML in both languages; throws SlideTextError on any problem. */
export function parseSlideText(source: string, file: string): { pt: string; en: string } {
  const lines = source.replace(/^\uFEFF/, '').split(/\r\n|\r|\n/);
  const sections = new Map<Lang, { start: number; lines: Line[] }>();
  let current: Line[] | undefined;

  lines.forEach((text, i) => {
    const no = i + 1;
    const marker = SECTION.exec(text.trimEnd());
    if (marker) {
      const name = (marker[1] ?? '').trim();
      const lang = LANGS.find((l) => l === name);
      if (!lang) {
        throw new SlideTextError(
          file,
          no,
          undefined,
          `unknown section "${text.trim()}": the sections are "::: pt" and "::: en"`,
        );
      }
      const earlier = sections.get(lang);
      if (earlier) {
        throw new SlideTextError(
          file,
          no,
          lang,
          `second "::: ${lang}" section (the first is at line ${earlier.start})`,
        );
      }
      current = [];
      sections.set(lang, { start: no, lines: current });
    } else if (current) {
      current.push({ text: text.trimEnd(), no, col: 0 });
    } else if (text.trim() !== '') {
      throw new SlideTextError(
        file,
        no,
        undefined,
        'text outside a section: start the file with "::: pt" or "::: en"',
      );
    }
  });

  const html = (lang: Lang): string => {
    const section = sections.get(lang);
    if (!section) throw new SlideTextError(file, undefined, lang, `no "::: ${lang}" section`);
    const blocks = parseBlocks(section.lines, { file, lang }, false);
    if (blocks.length === 0) {
      throw new SlideTextError(file, section.start, lang, `the "::: ${lang}" section is empty`);
    }
    return blocks.join('\n');
  };
  return { pt: html('pt'), en: html('en') };
}

// ---------------------------------------------------------------------------------------------
// Blocks

function isBlank(line: Line): boolean {
  return line.text.trim() === '';
}

/** Whether a line begins a block other than a paragraph (so it ends a paragraph or a list item). */
function startsBlock(text: string): boolean {
  return BULLET.test(text) || NUMBERED.test(text) || text.startsWith('>') || HEADING.test(text);
}

/**
 * Whether a `$$ … $$` formula is still open after this line, given whether it was open before.
 * Mirrors the inline scanner closely enough for block structure: escapes, code spans and inline
 * math on the same line are skipped, so only a real `$$` opens or closes a display formula.
 */
function displayOpenAfter(text: string, open: boolean): boolean {
  let i = 0;
  while (i < text.length) {
    const c = text[i];
    if (c === '\\') {
      i += 2;
    } else if (text.startsWith('$$', i)) {
      open = !open;
      i += 2;
    } else if (open) {
      i += 1;
    } else if (c === '`') {
      const run = backtickRun(text, i);
      const close = findBacktickRun(text, i + run, run);
      i = close < 0 ? i + run : close + run;
    } else if (c === '$') {
      const close = findMathEnd(text, i + 1, '$');
      i = close < 0 ? text.length : close + 1;
    } else {
      i += 1;
    }
  }
  return open;
}

/**
 * Collects the lines of one paragraph or list item: from `first`, up to a blank line or the start
 * of another block, except that every line of an open `$$ … $$` formula belongs to it.
 */
function collect(
  lines: readonly Line[],
  first: number,
  firstText: Line,
): { body: Line[]; next: number } {
  const body = [firstText];
  let open = displayOpenAfter(firstText.text, false);
  let i = first + 1;
  for (; i < lines.length; i++) {
    const line = lines[i];
    if (!line) break;
    if (!open && (isBlank(line) || startsBlock(line.text) || INDENTED_ITEM.test(line.text))) break;
    const trimmed = line.text.replace(/^\s+/, '');
    body.push({ text: trimmed, no: line.no, col: line.col + line.text.length - trimmed.length });
    open = displayOpenAfter(trimmed, open);
  }
  return { body, next: i };
}

function parseBlocks(lines: readonly Line[], ctx: Context, inNote: boolean): string[] {
  const blocks: string[] = [];
  const fail = (line: Line, detail: string): SlideTextError =>
    new SlideTextError(ctx.file, line.no, ctx.lang, detail, line.col + 1);

  let i = 0;
  while (i < lines.length) {
    const line = lines[i];
    if (!line) break;
    const { text } = line;
    if (isBlank(line)) {
      i += 1;
    } else if (INDENTED_ITEM.test(text)) {
      throw fail(line, 'an indented list item: lists do not nest, start items at the line start');
    } else if (HEADING.test(text)) {
      throw fail(line, 'headings are not supported (write \\# for a literal "#")');
    } else if (text.startsWith('>')) {
      if (inNote) throw fail(line, 'a note cannot hold another note');
      const match = NOTE.exec(text);
      if (!match)
        throw fail(line, 'only "> note:" asides are supported (write \\> for a literal ">")');
      const body: Line[] = [];
      for (; i < lines.length; i++) {
        const l = lines[i];
        if (!l?.text.startsWith('>')) break;
        const cut = body.length === 0 ? match[0].length : l.text.startsWith('> ') ? 2 : 1;
        body.push({ text: l.text.slice(cut), no: l.no, col: l.col + cut });
      }
      const inner = parseBlocks(body, ctx, true);
      if (inner.length === 0) throw fail(line, 'an empty note');
      blocks.push(`<aside class="note">\n${inner.join('\n')}\n</aside>`);
    } else if (BULLET.test(text) || NUMBERED.test(text)) {
      const ordered = NUMBERED.test(text);
      const marker = ordered ? NUMBERED : BULLET;
      const start = ordered ? Number(NUMBERED.exec(text)?.[1]) : 1;
      const items: string[] = [];
      for (;;) {
        const item = lines[i];
        const cut = item ? (marker.exec(item.text)?.[0].length ?? -1) : -1;
        if (!item || cut < 0) break;
        const { body, next } = collect(lines, i, {
          text: item.text.slice(cut),
          no: item.no,
          col: item.col + cut,
        });
        if (body.every((l) => l.text.trim() === '')) throw fail(item, 'an empty list item');
        items.push(`<li>${inline(body, ctx).html}</li>`);
        // Blank lines between items of the same kind keep the list going.
        let after = next;
        while (lines[after]?.text.trim() === '') after += 1;
        const following = lines[after];
        if (!following || !marker.test(following.text)) {
          i = next;
          break;
        }
        i = after;
      }
      const tag = ordered ? 'ol' : 'ul';
      const attrs = ordered && start !== 1 ? ` start="${start}"` : '';
      blocks.push(`<${tag}${attrs}>\n${items.join('\n')}\n</${tag}>`);
    } else {
      const { body, next } = collect(lines, i, line);
      const { html, onlyDisplayMath } = inline(body, ctx);
      // A paragraph that is just one `$$ … $$` formula is the formula itself (a block already).
      blocks.push(onlyDisplayMath ? html.trim() : `<p>${html}</p>`);
      i = next;
    }
  }
  return blocks;
}

// ---------------------------------------------------------------------------------------------
// Inline

function backtickRun(text: string, at: number): number {
  let n = 0;
  while (text[at + n] === '`') n += 1;
  return n;
}

/** The index of the next run of exactly `length` backticks at or after `from`, or -1. */
function findBacktickRun(text: string, from: number, length: number): number {
  let i = text.indexOf('`', from);
  while (i >= 0) {
    const run = backtickRun(text, i);
    if (run === length) return i;
    i = text.indexOf('`', i + run);
  }
  return -1;
}

/** The index of the next unescaped `close` (`$` or `$$`) at or after `from`, or -1. */
function findMathEnd(text: string, from: number, close: '$' | '$$'): number {
  for (let i = from; i < text.length; i++) {
    if (text[i] === '\\') i += 1;
    else if (text.startsWith(close, i)) return i;
  }
  return -1;
}

function isSpace(c: string | undefined): boolean {
  return c === undefined || /\s/.test(c);
}

/** A quote after a space, the start or an opening bracket opens; one before a space, the end or
 * punctuation closes; a double one between a dash (or `*`) and a word opens. */
const OPENS_AFTER = /^[\s([{“‘]$/;
const CLOSES_BEFORE = /^[\s.,;:!?)\]}]$/;
const OPENS_AFTER_IF_NOT_CLOSING = /^[\u2013\u2014/*-]$/;

/**
 * A run of prose with its straight quotes made curly. `before` and `after` are the source
 * characters around the run (undefined at the block's ends), which decide a quote at its edge.
 */
function curlyQuotes(plain: string, before: string | undefined, after: string | undefined): string {
  return plain.replace(/["']/g, (quote, at: number) => {
    const previous = at > 0 ? plain[at - 1] : before;
    const next = at + 1 < plain.length ? plain[at + 1] : after;
    const closing = next === undefined || CLOSES_BEFORE.test(next);
    const afterSpace = previous === undefined || OPENS_AFTER.test(previous);
    // An apostrophe is far commoner than an opening single quote (**slerp**'s).
    if (quote === "'") return afterSpace && !closing ? '‘' : '’';
    return afterSpace || (!closing && OPENS_AFTER_IF_NOT_CLOSING.test(previous)) ? '“' : '”';
  });
}

const SAFE_URL = /^(?:https?:\/\/[^\s/?#]+|\.\.?\/)[^\s]*$/i;

interface Frame {
  readonly kind: 'root' | 'strong' | 'em' | 'link';
  readonly at: number;
  readonly out: string[];
}

/** Converts the inline content of one block (its lines joined by newlines) to HTML. */
function inline(lines: readonly Line[], ctx: Context): { html: string; onlyDisplayMath: boolean } {
  const text = lines.map((l) => l.text).join('\n');
  const starts: number[] = [];
  lines.reduce((offset, l) => (starts.push(offset), offset + l.text.length + 1), 0);

  const fail = (offset: number, detail: string): SlideTextError => {
    let k = starts.length - 1;
    while (k > 0 && (starts[k] ?? 0) > offset) k -= 1;
    const line = lines[k] ?? lines[0];
    const column = (line?.col ?? 0) + offset - (starts[k] ?? 0) + 1;
    return new SlideTextError(ctx.file, line?.no, ctx.lang, detail, column);
  };

  const math = (start: number, tex: string, display: boolean): string => {
    try {
      return renderMath(tex, display);
    } catch (error) {
      const position = error instanceof katex.ParseError ? error.position : undefined;
      const open = display ? 2 : 1;
      const message = error instanceof Error ? error.message : String(error);
      throw fail(start + open + (position ?? 0), message);
    }
  };

  const stack: Frame[] = [{ kind: 'root', at: 0, out: [] }];
  const top = (): Frame => stack[stack.length - 1] as Frame;
  const emit = (html: string): void => {
    top().out.push(html);
  };
  let displays = 0;
  let other = false;

  let i = 0;
  while (i < text.length) {
    const c = text[i] as string;
    if (c === '\\') {
      const next = text[i + 1];
      if (next !== undefined && ASCII_PUNCTUATION.test(next)) {
        emit(escapeHtml(next));
        other = true;
        i += 2;
      } else {
        emit('\\');
        other = true;
        i += 1;
      }
    } else if (text.startsWith('<kbd>', i)) {
      const close = text.indexOf('</kbd>', i);
      if (close < 0) throw fail(i, 'unclosed <kbd> (a key is written <kbd>Shift</kbd>)');
      emit(`<kbd>${escapeHtml(text.slice(i + 5, close))}</kbd>`);
      other = true;
      i = close + 6;
    } else if (c === '`') {
      const run = backtickRun(text, i);
      const close = findBacktickRun(text, i + run, run);
      if (close < 0) throw fail(i, 'unclosed `code` (write \\` for a literal backtick)');
      let code = text.slice(i + run, close).replace(/\n/g, ' ');
      if (/^ .*\S.* $/.test(code)) code = code.slice(1, -1);
      emit(`<code>${escapeHtml(code)}</code>`);
      other = true;
      i = close + run;
    } else if (c === '$') {
      const display = text.startsWith('$$', i);
      const delimiter = display ? '$$' : '$';
      const close = findMathEnd(text, i + delimiter.length, delimiter);
      if (close < 0) {
        throw fail(i, `unclosed ${delimiter} formula (write \\$ for a literal dollar sign)`);
      }
      const start = i;
      const tex = text.slice(i + delimiter.length, close);
      i = close + delimiter.length;
      // Punctuation right after a short inline formula, and a "(" right before it, stay on its
      // line: Chromium would break between KaTeX's box and a "." (even across a word joiner),
      // leaving it alone at the next line's start. A long formula keeps its own breaks (a phone
      // needs them).
      const short = !display && tex.length <= NO_BREAK_TEX;
      const stuck = short ? (TRAILING.exec(text.slice(i)) ?? [''])[0] : '';
      const out = top().out;
      const before = out[out.length - 1] ?? '';
      const opening = short && before.endsWith('(') ? '(' : '';
      if (opening) out[out.length - 1] = before.slice(0, -1);
      emit(
        stuck || opening
          ? `<span class="no-break">${opening}${math(start, tex, false)}${escapeHtml(stuck)}</span>`
          : math(start, tex, display),
      );
      i += stuck.length;
      if (display) displays += 1;
      else other = true;
    } else if (c === '*') {
      let run = 0;
      while (text[i + run] === '*') run += 1;
      const frame = top();
      const leftFlanking = !isSpace(text[i + run]);
      const rightFlanking = !isSpace(text[i - 1]);
      if (frame.kind === 'em' && rightFlanking) {
        stack.pop();
        emit(`<em>${frame.out.join('')}</em>`);
        i += 1;
      } else if (frame.kind === 'strong' && run >= 2 && rightFlanking) {
        stack.pop();
        emit(`<strong>${frame.out.join('')}</strong>`);
        i += 2;
      } else if (leftFlanking) {
        const kind = run >= 2 ? 'strong' : 'em';
        stack.push({ kind, at: i, out: [] });
        i += kind === 'strong' ? 2 : 1;
      } else {
        emit('*'.repeat(run));
        i += run;
      }
      other = true;
    } else if (c === '[') {
      stack.push({ kind: 'link', at: i, out: [] });
      i += 1;
    } else if (c === ']' && top().kind === 'link') {
      const frame = stack.pop() as Frame;
      const label = frame.out.join('');
      if (text[i + 1] === '(') {
        const end = text.indexOf(')', i + 2);
        if (end < 0) throw fail(i + 1, 'unclosed link URL: "[text](url)"');
        const url = text.slice(i + 2, end);
        if (!SAFE_URL.test(url)) {
          throw fail(i + 2, `link URL "${url}" is not allowed: use http(s)://…, ./… or ../…`);
        }
        if (stack.some((f) => f.kind === 'link')) throw fail(frame.at, 'a link inside a link');
        emit(`<a href="${escapeHtml(url)}">${label}</a>`);
        i = end + 1;
      } else {
        emit(`[${label}]`);
        i += 1;
      }
      other = true;
    } else {
      // A run of plain text, up to the next character that may mean something.
      let end = i + 1;
      while (end < text.length && !/[\\`$*[\]<]/.test(text[end] as string)) end += 1;
      const plain = text.slice(i, end);
      emit(escapeHtml(curlyQuotes(plain, text[i - 1], text[end])));
      if (plain.trim() !== '') other = true;
      i = end;
    }
  }

  while (stack.length > 1) {
    const frame = stack.pop() as Frame;
    if (frame.kind === 'link') {
      // A "[" that never met its "](url)" was just a bracket.
      emit(`[${frame.out.join('')}`);
      other = true;
    } else {
      const mark = frame.kind === 'strong' ? '**' : '*';
      throw fail(frame.at, `unclosed ${mark} (write \\* for a literal asterisk)`);
    }
  }
  return { html: top().out.join(''), onlyDisplayMath: displays === 1 && !other };
}
