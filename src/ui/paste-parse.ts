/**
 * The rotation converter's paste box: reads 3, 4, 9 or 16 numbers from whatever a student pastes —
 * JSON or numpy `[[1, 0, 0], …]` (also `array([...])`, `np.array`, `dtype=…`), Mathematica
 * `{{1, 0, 0}, …}`, MATLAB `1 0 0; 0 1 0; 0 0 1`, a browser's `Float32Array(4) [0, 0, 0, 1]`, or a
 * labelled quaternion `w: 1, x: 0, y: 0, z: 0` / `q0=1 q1=0 q2=0 q3=0`. Pure, never throws.
 *
 * Separators: spaces, tabs, newlines, `,` `;` and brackets `[] {} ()`. Numbers: `1`, `-0.5`, `.5`,
 * `1.`, `1e-3`, and the typographic minus `−` (U+2212, as the lesson's formulas print it). Decimal
 * commas are read where they cannot be separators: numbers split by semicolons, as the lesson's
 * pt-BR readouts write them (`(0,694; −0,329; 0,537; −0,350)`), with no decimal point in the text
 * and at most one comma, between two digits, in each piece. Elsewhere `0,5` is the two numbers 0
 * and 5, and text that looks like it uses decimal commas is refused with a message saying so.
 */
import { determinant, orthogonalityError, ROTATION_TOLERANCE } from '../math/matrix';
import type { Bilingual } from './bilingual';

export type { Bilingual };

export type QuaternionOrder = 'xyzw' | 'wxyz' | 'ambiguous';

/** A 3×3 matrix and how close it is to a rotation (a `matrix3` result, a `matrix4`'s block). */
export interface Matrix3Info {
  /** Rows as written (for a `matrix4`'s block: see its `layout`). */
  readonly rowMajor: number[];
  /** The same matrix column-major, as the math module's `mat3`. */
  readonly columnMajor: number[];
  /** orthogonalityError ≤ ROTATION_TOLERANCE and |determinant − 1| ≤ ROTATION_TOLERANCE. */
  readonly isRotation: boolean;
  /** ‖RRᵀ − I‖ (Frobenius); Infinity when entries are so large the products overflow. */
  readonly orthogonalityError: number;
  readonly determinant: number;
}

export interface TokenPosition {
  readonly text: string;
  /** 0-based offset in the pasted text (UTF-16 units). */
  readonly index: number;
  /** 1-based. */
  readonly line: number;
  /** 1-based. */
  readonly column: number;
}

export type PasteResult =
  | {
      readonly kind: 'euler-or-rotation-vector';
      /** As written; if labelled x/y/z, in x, y, z order. */
      readonly values: [number, number, number];
    }
  | {
      readonly kind: 'quaternion';
      /**
       * As written. Labelled in the order w x y z → 'wxyz'; x y z w → 'xyzw'; labelled in any other
       * order → reordered to x, y, z, w and 'xyzw'. Unlabelled → 'ambiguous' (the caller's choice).
       */
      readonly values: [number, number, number, number];
      readonly order: QuaternionOrder;
    }
  | ({ readonly kind: 'matrix3' } & Matrix3Info)
  | {
      readonly kind: 'matrix4';
      /** All 16 numbers, rows as written. */
      readonly rowMajor: number[];
      /**
       * The upper-left 3×3 block as a matrix acting on column vectors (the site's convention): as
       * written for 'column-vectors' and 'projective', transposed for 'row-vectors'.
       */
      readonly rotation: Matrix3Info;
      /** [tx, ty, tz]: the last column's top three, or for 'row-vectors' the last row's first three. */
      readonly translation: [number, number, number];
      readonly hasTranslation: boolean;
      /**
       * 'column-vectors': last row 0 0 0 1 (an affine transform acting on column vectors).
       * 'row-vectors': last column 0 0 0 1 but not the last row — translation in the last row, as
       * row-vector (DirectX) matrices or a column-major array (gl-matrix's mat4) printed flat.
       * 'projective': neither; only the 3×3 block and last column are used.
       */
      readonly layout: 'column-vectors' | 'row-vectors' | 'projective';
      /** For the two unusual layouts, what was assumed, to show the student. */
      readonly note?: Bilingual;
    }
  | {
      readonly kind: 'error';
      readonly message: Bilingual;
      /** How many numbers were read. */
      readonly found: number;
      /** The first token that is not a number, separator or known label/word. */
      readonly token?: TokenPosition;
    };

/* ---------------------------------------------------------------------------------------------- */
/* Tokens                                                                                          */

const SEPARATORS = new Set([
  ' ',
  '\t',
  '\n',
  '\r',
  '\f',
  '\v',
  ',',
  ';',
  '[',
  ']',
  '{',
  '}',
  '(',
  ')',
]);
const LABEL_MARKS = new Set([':', '=']);
const NUMBER = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?$/;
const NON_FINITE = /^[+-]?(?:nan|inf|infinity)$/i;
const TYPED_ARRAY = /^(?:float32array|float64array|array)$/;
const LENGTH_AFTER_TYPED_ARRAY = /^\(\s*\d+\s*\)/;

/** Words that wrappers print around the numbers, skipped (compared in lower case). */
const IGNORED = new Set([
  'array',
  'np.array',
  'numpy.array',
  'matrix',
  'np.matrix',
  'numpy.matrix',
  'float32array',
  'float64array',
  'dtype',
  'float32',
  'float64',
  'np.float32',
  'np.float64',
  'quat',
  'quaternion',
]);

type Component = 'x' | 'y' | 'z' | 'w';
const LABELS = new Map<string, Component>([
  ['x', 'x'],
  ['y', 'y'],
  ['z', 'z'],
  ['w', 'w'],
  ['qx', 'x'],
  ['qy', 'y'],
  ['qz', 'z'],
  ['qw', 'w'],
  ['q0', 'w'],
  ['q1', 'x'],
  ['q2', 'y'],
  ['q3', 'z'],
]);

interface NumberToken {
  readonly value: number;
  readonly text: string;
  /** Text between the previous number and this one, when nothing but separators lies there. */
  readonly gap: string | undefined;
  readonly label: Component | undefined;
}

interface Scan {
  readonly numbers: NumberToken[];
  readonly bad: { readonly position: TokenPosition; readonly nonFinite: boolean } | undefined;
  readonly labelError: Bilingual | undefined;
}

function isSeparator(c: string): boolean {
  return SEPARATORS.has(c) || LABEL_MARKS.has(c);
}

function positionOf(text: string, index: number, token: string): TokenPosition {
  let line = 1;
  let lineStart = 0;
  for (let i = 0; i < index; i++) {
    if (text[i] === '\n') {
      line++;
      lineStart = i + 1;
    }
  }
  return { text: token, index, line, column: index - lineStart + 1 };
}

function scan(text: string): Scan {
  const numbers: NumberToken[] = [];
  let bad: Scan['bad'];
  let labelError: Bilingual | undefined;
  let pendingLabel: { name: string; component: Component } | undefined;
  let gapStart: number | undefined = 0; // undefined once a non-number word breaks the run
  let i = 0;
  while (i < text.length) {
    if (isSeparator(text[i] as string)) {
      i++;
      continue;
    }
    const start = i;
    while (i < text.length && !isSeparator(text[i] as string)) i++;
    const word = text.slice(start, i);
    const normalized = word.replace(/\u2212/g, '-');
    const lower = normalized.toLowerCase();
    if (NUMBER.test(normalized)) {
      const value = Number(normalized);
      if (!Number.isFinite(value)) {
        bad ??= { position: positionOf(text, start, word), nonFinite: true };
      } else {
        const gap =
          gapStart === undefined || numbers.length === 0 ? undefined : text.slice(gapStart, start);
        numbers.push({ value: value + 0, text: normalized, gap, label: pendingLabel?.component });
        pendingLabel = undefined;
      }
      gapStart = i;
      continue;
    }
    gapStart = undefined;
    let j = i;
    while (j < text.length && /\s/.test(text[j] as string)) j++;
    const marked = LABEL_MARKS.has(text[j] ?? '');
    const component = LABELS.get(lower);
    if (component && marked) {
      if (pendingLabel)
        labelError ??= {
          pt: `O rótulo "${pendingLabel.name}" não tem número depois dele.`,
          en: `The label "${pendingLabel.name}" has no number after it.`,
        };
      pendingLabel = { name: word, component };
      continue;
    }
    if (IGNORED.has(lower)) {
      if (TYPED_ARRAY.test(lower)) {
        const length = LENGTH_AFTER_TYPED_ARRAY.exec(text.slice(i));
        if (length) i += length[0].length;
      }
      continue;
    }
    bad ??= { position: positionOf(text, start, word), nonFinite: NON_FINITE.test(normalized) };
  }
  if (pendingLabel)
    labelError ??= {
      pt: `O rótulo "${pendingLabel.name}" não tem número depois dele.`,
      en: `The label "${pendingLabel.name}" has no number after it.`,
    };
  return { numbers, bad, labelError };
}

/* ---------------------------------------------------------------------------------------------- */
/* Messages                                                                                        */

const EXPECTED = { pt: 'esperava 3, 4, 9 ou 16', en: 'expected 3, 4, 9 or 16' };
const DECIMAL_COMMA_HINT: Bilingual = {
  pt: ' Vírgula decimal não é aceita: escreva 0.5, não 0,5.',
  en: ' Decimal commas are not supported: write 0.5, not 0,5.',
};

function error(message: Bilingual, found: number, token?: TokenPosition): PasteResult {
  return token ? { kind: 'error', message, found, token } : { kind: 'error', message, found };
}

function shown(token: string): string {
  const chars = Array.from(token);
  return JSON.stringify(chars.length > 30 ? `${chars.slice(0, 30).join('')}…` : token);
}

function where(text: string, p: TokenPosition): Bilingual {
  return text.includes('\n')
    ? { pt: `linha ${p.line}, coluna ${p.column}`, en: `line ${p.line}, column ${p.column}` }
    : { pt: `coluna ${p.column}`, en: `column ${p.column}` };
}

function countMessage(found: number, hint: boolean): Bilingual {
  const extra = hint ? DECIMAL_COMMA_HINT : { pt: '', en: '' };
  if (found === 0)
    return {
      pt: `Não encontrei nenhum número; ${EXPECTED.pt}.${extra.pt}`,
      en: `Found no numbers; ${EXPECTED.en}.${extra.en}`,
    };
  return {
    pt: `Encontrei ${found} ${found === 1 ? 'número' : 'números'}; ${EXPECTED.pt}.${extra.pt}`,
    en: `Found ${found} ${found === 1 ? 'number' : 'numbers'}; ${EXPECTED.en}.${extra.en}`,
  };
}

/* ---------------------------------------------------------------------------------------------- */
/* Shapes                                                                                          */

function toColumnMajor(rowMajor: number[]): number[] {
  return [0, 3, 6, 1, 4, 7, 2, 5, 8].map((k) => rowMajor[k] ?? 0);
}

function matrix3Info(rowMajor: number[]): Matrix3Info {
  const columnMajor = toColumnMajor(rowMajor);
  return { rowMajor, columnMajor, ...checks(columnMajor) };
}

function checks(columnMajor: number[]): Omit<Matrix3Info, 'rowMajor' | 'columnMajor'> {
  const error = orthogonalityError(columnMajor);
  const det = determinant(columnMajor);
  const orthogonality = Number.isNaN(error) ? Infinity : error;
  const detValue = Number.isNaN(det) ? Infinity : det;
  return {
    isRotation: orthogonality <= ROTATION_TOLERANCE && Math.abs(detValue - 1) <= ROTATION_TOLERANCE,
    orthogonalityError: orthogonality,
    determinant: detValue,
  };
}

const AFFINE_TOLERANCE = 1e-9;

function isUnitRow(a: number, b: number, c: number, d: number): boolean {
  return (
    Math.abs(a) <= AFFINE_TOLERANCE &&
    Math.abs(b) <= AFFINE_TOLERANCE &&
    Math.abs(c) <= AFFINE_TOLERANCE &&
    Math.abs(d - 1) <= AFFINE_TOLERANCE
  );
}

function matrix4(m: number[]): PasteResult {
  const at = (r: number, c: number) => m[4 * r + c] ?? 0;
  const lastRowUnit = isUnitRow(at(3, 0), at(3, 1), at(3, 2), at(3, 3));
  const lastColumnUnit = isUnitRow(at(0, 3), at(1, 3), at(2, 3), at(3, 3));
  const block = (transpose: boolean) => {
    const out: number[] = [];
    for (let r = 0; r < 3; r++)
      for (let c = 0; c < 3; c++) out.push(transpose ? at(c, r) : at(r, c));
    return out;
  };
  let layout: 'column-vectors' | 'row-vectors' | 'projective';
  let translation: [number, number, number];
  let note: Bilingual | undefined;
  if (lastRowUnit) {
    layout = 'column-vectors';
    translation = [at(0, 3), at(1, 3), at(2, 3)];
  } else if (lastColumnUnit) {
    layout = 'row-vectors';
    translation = [at(3, 0), at(3, 1), at(3, 2)];
    note = {
      pt: 'A translação está na última linha: li a matriz como transposta (convenção de vetores-linha, ou um mat4 coluna-a-coluna impresso em sequência).',
      en: 'The translation is in the last row: the matrix was read transposed (row-vector convention, or a column-major mat4 printed flat).',
    };
  } else {
    layout = 'projective';
    translation = [at(0, 3), at(1, 3), at(2, 3)];
    note = {
      pt: 'A última linha não é 0 0 0 1: a matriz é projetiva. Usei só o bloco 3×3 de cima à esquerda (e a última coluna como translação).',
      en: 'The last row is not 0 0 0 1: the matrix is projective. Only the upper-left 3×3 block was used (and the last column as the translation).',
    };
  }
  const base = {
    kind: 'matrix4' as const,
    rowMajor: m,
    rotation: matrix3Info(block(layout === 'row-vectors')),
    translation,
    hasTranslation: translation.some((t) => t !== 0),
    layout,
  };
  return note ? { ...base, note } : base;
}

/** Puts labelled components in the order `order`; undefined if the labels are not exactly those. */
function byLabels(numbers: NumberToken[], order: readonly Component[]): number[] | undefined {
  if (numbers.length !== order.length) return undefined;
  const out: number[] = [];
  for (const component of order) {
    const matches = numbers.filter((n) => n.label === component);
    if (matches.length !== 1) return undefined;
    out.push((matches[0] as NumberToken).value);
  }
  return out;
}

function labelled(numbers: NumberToken[]): PasteResult {
  const found = numbers.length;
  if (numbers.some((n) => n.label === undefined))
    return error(
      {
        pt: 'Alguns números têm rótulo (como w: ou q0=) e outros não: rotule todos ou nenhum.',
        en: 'Some numbers are labelled (like w: or q0=) and others are not: label all or none.',
      },
      found,
    );
  const written = numbers.map((n) => n.label).join('');
  if (found === 4) {
    const xyzw = byLabels(numbers, ['x', 'y', 'z', 'w']);
    if (xyzw) {
      const [x = 0, y = 0, z = 0, w = 0] = xyzw;
      if (written === 'wxyz') return { kind: 'quaternion', values: [w, x, y, z], order: 'wxyz' };
      return { kind: 'quaternion', values: [x, y, z, w], order: 'xyzw' };
    }
  }
  if (found === 3) {
    const xyz = byLabels(numbers, ['x', 'y', 'z']);
    if (xyz) {
      const [x = 0, y = 0, z = 0] = xyz;
      return { kind: 'euler-or-rotation-vector', values: [x, y, z] };
    }
  }
  return error(
    {
      pt: 'Os rótulos não servem: use w, x, y, z (ou q0, q1, q2, q3) uma vez cada para um quatérnio, ou x, y, z para um vetor.',
      en: 'The labels do not fit: use w, x, y, z (or q0, q1, q2, q3) once each for a quaternion, or x, y, z for a vector.',
    },
    found,
  );
}

/* ---------------------------------------------------------------------------------------------- */

/** Reads a pasted rotation; see the module comment and `PasteResult`. Never throws. */
export function parseRotationText(text: string): PasteResult {
  try {
    return parse(typeof text === 'string' ? text : '');
  } catch {
    return error({ pt: 'Não consegui ler o texto.', en: 'Could not read the text.' }, 0);
  }
}

/** `text` with its decimal commas made points, when it is written that way (module comment). */
function withDecimalPoints(text: string): string {
  if (!text.includes(';') || /\d\.|\.\d/.test(text)) return text;
  const pieces = text.split(/[;\n]/);
  const decimal = /(?<=\d),(?=\d)/g;
  const commas = (piece: string) => piece.split(',').length - 1;
  const decimalOnly = pieces.every(
    (piece) => commas(piece) <= 1 && commas(piece) === (piece.match(decimal)?.length ?? 0),
  );
  return decimalOnly ? text.replace(decimal, '.') : text;
}

function parse(original: string): PasteResult {
  // Same length: the positions in messages still point into what was pasted.
  const text = withDecimalPoints(original);
  const { numbers, bad, labelError } = scan(text);
  const found = numbers.length;
  if (bad) {
    const p = bad.position;
    const at = where(text, p);
    return error(
      bad.nonFinite
        ? {
            pt: `${shown(p.text)} (${at.pt}) não é um número finito (ou é grande demais).`,
            en: `${shown(p.text)} (${at.en}) is not a finite number (or is too large).`,
          }
        : {
            pt: `Não entendi ${shown(p.text)} (${at.pt}). Separe os números com espaços, vírgulas, ponto e vírgula ou colchetes.`,
            en: `Could not read ${shown(p.text)} (${at.en}). Separate the numbers with spaces, commas, semicolons or brackets.`,
          },
      found,
      p,
    );
  }
  if (labelError) return error(labelError, found);

  // "0,5 0,5": a comma tight between two integers, and numbers on one line split only by spaces.
  const tightComma = numbers.some(
    (n, k) =>
      n.gap === ',' && /^\d+$/.test(n.text) && /^[+-]?\d+$/.test(numbers[k - 1]?.text ?? ''),
  );
  const spacesOnly = numbers.some((n) => n.gap !== undefined && /^[ \t]+$/.test(n.gap));
  if (tightComma && spacesOnly)
    return error(
      {
        pt: 'Parece haver vírgulas decimais (como em 0,5), que não são aceitas: escreva 0.5. Se as vírgulas separam números, use só vírgulas ou ponha um espaço depois delas.',
        en: 'This looks like it uses decimal commas (as in 0,5), which are not supported: write 0.5. If the commas separate numbers, use only commas or put a space after them.',
      },
      found,
    );

  if (numbers.some((n) => n.label !== undefined)) return labelled(numbers);

  const values = numbers.map((n) => n.value);
  const [a = 0, b = 0, c = 0, d = 0] = values;
  switch (found) {
    case 3:
      return { kind: 'euler-or-rotation-vector', values: [a, b, c] };
    case 4:
      return { kind: 'quaternion', values: [a, b, c, d], order: 'ambiguous' };
    case 9:
      return { kind: 'matrix3', ...matrix3Info(values) };
    case 16:
      return matrix4(values);
    default:
      return error(countMessage(found, tightComma), found);
  }
}
