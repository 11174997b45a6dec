/**
 * What the exercise page checks in a student's vertex shader before the driver sees it: its size,
 * its language version (told apart by `#version`) and its loops. A loop the grader cannot bound
 * (while, do … while, or a for loop whose header is not a counter running between literal numbers)
 * could hang the GPU, so it is refused with a message at its line. Pure: no DOM, no WebGL.
 */
import type { Bilingual } from '../../ui/shell/bilingual';

import { MAX_SOURCE_BYTES } from './limits';

export { MAX_SOURCE_BYTES };
/** The most times one for loop may run. */
export const MAX_LOOP_ITERATIONS = 1024;
/** The most iterations all loops may have together, multiplied (a bound for any nesting). */
export const MAX_LOOP_PRODUCT = 65536;

/** GLSL ES 3.00 (WebGL2) or GLSL ES 1.00 (WebGL1; the default without `#version`). */
export type GlslVersion = '300 es' | '100';

export interface SourceProblem {
  /** 1-based line the problem is at (1 for the whole source). */
  readonly line: number;
  readonly message: Bilingual;
}

export interface SourceCheck {
  readonly version: GlslVersion;
  readonly problems: readonly SourceProblem[];
}

/** The source with its comments turned into spaces, newlines kept: line numbers stay true. */
export function stripComments(source: string): string {
  return source.replace(/\/\*[\s\S]*?(?:\*\/|$)|\/\/[^\n]*/g, (comment) =>
    comment.replace(/[^\n]/g, ' '),
  );
}

/** Bytes of UTF-8 in `text`. */
export function utf8Bytes(text: string): number {
  return new TextEncoder().encode(text).length;
}

/** The source's size problem, or null: over MAX_SOURCE_BYTES is refused before anything else. */
export function sizeProblem(source: string): SourceProblem | null {
  const bytes = utf8Bytes(source);
  if (bytes <= MAX_SOURCE_BYTES) return null;
  const kb = (n: number) => (n / 1024).toFixed(1);
  return {
    line: 1,
    message: {
      pt: `O código tem ${kb(bytes).replace('.', ',')} KB; o limite é ${kb(MAX_SOURCE_BYTES).replace('.', ',')} KB. Um vertex shader para esta tarefa cabe em bem menos.`,
      en: `The source is ${kb(bytes)} KB; the limit is ${kb(MAX_SOURCE_BYTES)} KB. A vertex shader for this exercise fits in far less.`,
    },
  };
}

function lineAt(text: string, index: number): number {
  let line = 1;
  for (let i = 0; i < index; i++) if (text.charCodeAt(i) === 10) line++;
  return line;
}

/** The `#version` the source declares (none means GLSL ES 1.00), or a problem at its line. */
export function glslVersion(source: string): GlslVersion | SourceProblem {
  const code = stripComments(source);
  const match = /^[ \t]*#[ \t]*version\b([^\n]*)/m.exec(code);
  if (!match) return '100';
  const declared = (match[1] ?? '').trim().replace(/\s+/g, ' ');
  if (declared === '300 es') return '300 es';
  if (declared === '100') return '100';
  return {
    line: lineAt(code, match.index),
    message: {
      pt: `“#version ${declared}” não serve aqui: use “#version 300 es” (WebGL2) ou “#version 100” (WebGL1, ou nenhuma linha #version).`,
      en: `“#version ${declared}” does not work here: use “#version 300 es” (WebGL2) or “#version 100” (WebGL1, or no #version line).`,
    },
  };
}

const NUMBER = String.raw`[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?`;
const IDENT = String.raw`[A-Za-z_]\w*`;
const INIT = new RegExp(
  String.raw`^(?:(?:highp|mediump|lowp)?\s*(?:int|float)\s+)?(${IDENT})\s*=\s*(${NUMBER})$`,
);
const CONDITION = new RegExp(String.raw`^(${IDENT})\s*(<=|>=|<|>|!=)\s*(${NUMBER})$`);
const STEP = new RegExp(
  String.raw`^(?:(${IDENT})\s*(\+\+|--)|(\+\+|--)\s*(${IDENT})|(${IDENT})\s*(\+=|-=)\s*(${NUMBER}))$`,
);

/** How many times a for loop with this header runs, or null when the header is not a plain counter. */
export function forLoopIterations(header: string): number | null {
  const parts = header.split(';').map((part) => part.trim().replace(/\s+/g, ' '));
  if (parts.length !== 3) return null;
  const init = INIT.exec(parts[0] as string);
  const condition = CONDITION.exec(parts[1] as string);
  const step = STEP.exec(parts[2] as string);
  if (!init || !condition || !step) return null;
  const name = init[1] as string;
  const stepName = step[1] ?? step[4] ?? step[5];
  if (condition[1] !== name || stepName !== name) return null;
  const start = Number(init[2]);
  const end = Number(condition[3]);
  const operator = step[2] ?? step[3] ?? step[6];
  const amount = step[7] === undefined ? 1 : Number(step[7]);
  const increment = operator === '++' || operator === '+=' ? amount : -amount;
  if (!Number.isFinite(start) || !Number.isFinite(end) || !(Math.abs(increment) > 0)) return null;
  const relation = condition[2] as string;
  // Each relation with the direction it needs; anything else never ends, or ends at once.
  const span = end - start;
  if (relation === '!=') {
    const count = span / increment;
    return Number.isInteger(count) && count >= 0 ? count : null;
  }
  const upward = relation === '<' || relation === '<=';
  if (upward !== increment > 0) return span === 0 && !relation.includes('=') ? 0 : null;
  const exact = span / increment;
  if (exact < 0) return 0;
  const inclusive = relation.includes('=');
  return Number.isInteger(exact) ? exact + (inclusive ? 1 : 0) : Math.ceil(exact);
}

/** The end (index after) of the body that starts at `from`: a `{…}` block or one statement. */
function bodyEnd(code: string, from: number): number {
  let i = from;
  while (i < code.length && /\s/.test(code[i] as string)) i++;
  if (code[i] !== '{') {
    const semicolon = code.indexOf(';', i);
    return semicolon < 0 ? code.length : semicolon + 1;
  }
  let depth = 0;
  for (; i < code.length; i++) {
    if (code[i] === '{') depth++;
    else if (code[i] === '}' && --depth === 0) return i + 1;
  }
  return code.length;
}

const LOOP_WORDS: Record<'while' | 'do', Bilingual> = {
  while: {
    pt: 'Laços “while” não são aceitos: o avaliador não consegue saber quantas vezes eles rodam (um laço sem fim trava a GPU). Use um for com limites numéricos, como for (int i = 0; i < 8; i++).',
    en: '“while” loops are not accepted: the grader cannot tell how many times they run (an endless loop hangs the GPU). Use a for loop with number bounds, such as for (int i = 0; i < 8; i++).',
  },
  do: {
    pt: 'Laços “do … while” não são aceitos: o avaliador não consegue saber quantas vezes eles rodam (um laço sem fim trava a GPU). Use um for com limites numéricos.',
    en: '“do … while” loops are not accepted: the grader cannot tell how many times they run (an endless loop hangs the GPU). Use a for loop with number bounds.',
  },
};

/** The loops the grader cannot bound, each at its line. */
export function loopProblems(source: string): SourceProblem[] {
  const code = stripComments(source);
  const problems: SourceProblem[] = [];
  let product = 1;
  let productReported = false;
  let openDo = false;
  for (const match of code.matchAll(/##|\b(while|do|for)\b/g)) {
    const index = match.index;
    const line = lineAt(code, index);
    const word = match[1];
    if (word === undefined) {
      problems.push({
        line,
        message: {
          pt: 'A colagem de símbolos “##” do pré-processador não é aceita aqui: ela pode esconder um laço do avaliador.',
          en: 'The preprocessor’s token pasting “##” is not accepted here: it can hide a loop from the grader.',
        },
      });
      continue;
    }
    if (word === 'while' || word === 'do') {
      // The while that closes a do … while was already reported with its do.
      if (word === 'while' && openDo) openDo = false;
      else problems.push({ line, message: LOOP_WORDS[word] });
      if (word === 'do') openDo = true;
      continue;
    }
    const open = /^\s*\(/.exec(code.slice(index + 3));
    let header: string | null = null;
    let after = index + 3;
    if (open) {
      let depth = 0;
      let i = index + 3 + open[0].length - 1;
      for (; i < code.length; i++) {
        if (code[i] === '(') depth++;
        else if (code[i] === ')' && --depth === 0) break;
      }
      if (i < code.length) {
        header = code.slice(index + 3 + open[0].length, i);
        after = i + 1;
      }
    }
    const count = header === null ? null : forLoopIterations(header);
    if (count === null) {
      problems.push({
        line,
        message: {
          pt: 'Este laço for não tem a forma que o avaliador sabe limitar: um contador com valor inicial e limite numéricos, como for (int i = 0; i < 8; i++).',
          en: 'This for loop is not in the form the grader can bound: a counter with a number start and limit, such as for (int i = 0; i < 8; i++).',
        },
      });
      continue;
    }
    const counter = (INIT.exec(
      (header as string).split(';')[0]?.trim().replace(/\s+/g, ' ') ?? '',
    )?.[1] ?? '') as string;
    const body = code.slice(after, bodyEnd(code, after));
    const assigned = new RegExp(
      String.raw`(?:\+\+|--)\s*\b${counter}\b|\b${counter}\b\s*(?:\+\+|--|[-+*/%]?=(?!=))`,
    );
    if (assigned.test(body)) {
      problems.push({
        line,
        message: {
          pt: `O laço muda o contador “${counter}” dentro do corpo; assim o avaliador não consegue saber quantas vezes ele roda.`,
          en: `The loop changes its counter “${counter}” inside its body, so the grader cannot tell how many times it runs.`,
        },
      });
      continue;
    }
    if (count > MAX_LOOP_ITERATIONS) {
      problems.push({
        line,
        message: {
          pt: `Este laço roda ${count} vezes; o limite é ${MAX_LOOP_ITERATIONS} por laço.`,
          en: `This loop runs ${count} times; the limit is ${MAX_LOOP_ITERATIONS} per loop.`,
        },
      });
      continue;
    }
    product *= Math.max(count, 1);
    if (product > MAX_LOOP_PRODUCT && !productReported) {
      productReported = true;
      problems.push({
        line,
        message: {
          pt: `Os laços juntos podem rodar mais de ${MAX_LOOP_PRODUCT} vezes por vértice (contando os encaixados, no pior caso); é demais para a GPU.`,
          en: `The loops together may run more than ${MAX_LOOP_PRODUCT} times per vertex (counting nested ones, at worst); that is too much for the GPU.`,
        },
      });
    }
  }
  return problems;
}

/** Everything checked before compiling: the size first (nothing else is read when it is too big). */
export function checkSource(source: string): SourceCheck {
  const size = sizeProblem(source);
  if (size) return { version: '100', problems: [size] };
  const version = glslVersion(source);
  const problems = loopProblems(source);
  if (typeof version !== 'string') return { version: '100', problems: [version, ...problems] };
  return { version, problems };
}
