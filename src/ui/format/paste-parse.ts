/**
 * The rotation converter's paste box: reads 3, 4, 9 or 16 numbers from whatever a student pastes —
 * JSON or numpy `[[1, 0, 0], …]` (also `array([...])`, `np.array`, `dtype=…`), Mathematica
 * `{{1, 0, 0}, …}`, MATLAB `1 0 0; 0 1 0; 0 0 1`, a browser's `Float32Array(4) [0, 0, 0, 1]`, a
 * labelled quaternion `w: 1, x: 0, y: 0, z: 0` / `q0=1 q1=0 q2=0 q3=0` — and everything this site
 * prints about a rotation, copied as it is, in either language: `q00,9513 q1−0,0449i …` (a
 * quaternion readout), `0,500 + 1,000i − 2,000j + 0,250k`, `⟨0,5000; (0,2598; 0,3464; 0,7500)⟩`,
 * `q = (0,694; …)`, `vec4(0,3317; …)`, a matrix one entry per line, `ZYX(90°; −30°; 45°)`,
 * `α = 30,0°, β = …`, `Vetor de rotação θ a = (…) rad`, an angle and an axis `120,0°, eixo a = (…)`.
 * Pure, never throws.
 *
 * Separators: white space (thin and no-break spaces too), `,` `;` and brackets `[] {} () ⟨⟩`.
 * Numbers: `1`, `-0.5`, `.5`, `1.`, `1e-3`, `1,00·10⁻⁴`, the typographic minus `−` (U+2212), a sign
 * standing alone before a number (`− 2,000j`), `°` after a number, `i` `j` `k` after a quaternion's
 * components. Decimal commas are read where they cannot be separators: no decimal point in the
 * text, no number with two commas (`1,0,0` is three numbers), every other comma followed by a
 * space. A readout's decorations are skipped: a name and its `=` or `:` (`q =`, `slerp(p, q, t) =`),
 * a remark in parentheses (`(para θ = …)`), words before the first number, and what follows a `:`
 * after a number; a convention (`XYZ`, `zyx`) or "rotation vector" named there is reported.
 */
import { isEulerSequence, type EulerSequence } from '../../math/euler';
import { determinant, orthogonalityError, ROTATION_TOLERANCE } from '../../math/matrix';
import type { Bilingual } from '../shell/bilingual';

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
      /** As written; if labelled x/y/z (or α/β/γ), in x, y, z (α, β, γ) order. */
      readonly values: [number, number, number];
      /** 'deg' when written with '°', 'rad' when with "rad"; else the reader's units. */
      readonly units?: 'deg' | 'rad';
      /** The convention the text names ("ZYX(90°; −30°; 45°)", "XYZ = …"). */
      readonly sequence?: EulerSequence;
      /**
       * A rotation vector θ a (radians), not Euler angles: labelled x, y, z, or named so
       * ("Vetor de rotação θ a = (…) rad").
       */
      readonly rotationVector?: true;
    }
  | {
      readonly kind: 'quaternion';
      /**
       * As written. Labelled in the order w x y z → 'wxyz'; x y z w → 'xyzw'; labelled in any other
       * order → reordered to x, y, z, w and 'xyzw'. Written q0 + q1 i + q2 j + q3 k or
       * ⟨q0, (q1, q2, q3)⟩ → 'wxyz'; vec4(…) → 'xyzw'. Otherwise 'ambiguous' (the caller's choice).
       */
      readonly values: [number, number, number, number];
      readonly order: QuaternionOrder;
    }
  | {
      readonly kind: 'axis-angle';
      /** Written first, with '°' ('deg') or followed by "rad" ('rad'). */
      readonly angle: number;
      readonly units: 'deg' | 'rad';
      /** As written (not normalized). */
      readonly axis: [number, number, number];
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

const SEPARATORS = new Set([',', ';', '[', ']', '{', '}', '(', ')', '⟨', '⟩']);
const LABEL_MARKS = new Set([':', '=']);
const NUMBER = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?$/;
const NON_FINITE = /^[+-]?(?:nan|inf|infinity)$/i;
const TYPED_ARRAY = /^(?:float32array|float64array|array)$/;
const LENGTH_AFTER_TYPED_ARRAY = /^\(\s*\d+\s*\)/;
const SUPERSCRIPTS = '⁰¹²³⁴⁵⁶⁷⁸⁹';
/** The site's scientific notation, "1,00·10⁻⁴" or "10⁻¹²" (format.ts's formatScientific). */
const SCIENTIFIC = /^([+-]?)(?:(\d.*)[·×])?10([⁻⁺]?[⁰¹²³⁴⁵⁶⁷⁸⁹]+)$/;
/** A quaternion readout's component name glued to its value, as its innerText reads: "q1−0,0449i". */
const GLUED_NAME = /^([pq])([0-3])(?=[+-]?[\d.])/i;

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
  'vec4',
  'rad',
]);

type Component = 'x' | 'y' | 'z' | 'w';
/** α, β and γ, the Euler angles in their order (yaw-pitch-roll's "α = 30,0°, β = …"), as x, y, z. */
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
  ['α', 'x'],
  ['β', 'y'],
  ['γ', 'z'],
]);
/** The quaternion units of "0,500 + 1,000i − 2,000j + 0,250k". */
const UNITS = new Map<string, Component>([
  ['i', 'x'],
  ['j', 'y'],
  ['k', 'z'],
]);

interface NumberToken {
  readonly value: number;
  readonly text: string;
  /** Text between the previous number and this one, when nothing but separators lies there. */
  readonly gap: string | undefined;
  readonly label: Component | undefined;
  /** The label as written ("w", "q0", "α"). */
  readonly labelName: string | undefined;
  /** i, j or k written after it. */
  readonly unit: Component | undefined;
  /** Written with '°'. */
  readonly degrees: boolean;
  /** Followed by "rad". */
  radians: boolean;
}

interface Scan {
  readonly numbers: NumberToken[];
  readonly bad: { readonly position: TokenPosition; readonly nonFinite: boolean } | undefined;
  readonly labelError: Bilingual | undefined;
  /** 'rad' was written. */
  readonly radians: boolean;
}

/** What the labels and words around the numbers said (see `decorations`). */
interface Hints {
  sequence: EulerSequence | undefined;
  rotationVector: boolean;
}

function isSpace(c: string): boolean {
  return /\s/.test(c); // also the thin and no-break spaces the site prints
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

/**
 * Whether the text writes decimal commas, as the site's pt-BR readouts do ("0,9035 0,1830"): it has
 * no decimal point, every comma either sits between two digits or is followed by a space, and no
 * number holds two commas ("1,0,0" is three numbers).
 */
function usesDecimalCommas(text: string): boolean {
  return (
    /\d,\d/.test(text) &&
    !/\d\.|\.\d/.test(text) &&
    !/\d,\d+,\d/.test(text) &&
    Array.from(text.matchAll(/,/g)).every(({ index }) => {
      const next = text[index + 1] ?? ' ';
      return isSpace(next) || (/\d/.test(text[index - 1] ?? '') && /\d/.test(next));
    })
  );
}

interface ReadNumber {
  readonly text: string;
  readonly label: Component | undefined;
  readonly unit: Component | undefined;
  readonly degrees: boolean;
}

/** A word as a number in one of the site's notations, or undefined (see the module comment). */
function readNumber(word: string): ReadNumber | undefined {
  let text = word.replace(/\u2212/g, '-').replace(',', '.');
  let label: Component | undefined;
  const glued = GLUED_NAME.exec(text);
  if (glued) {
    label = LABELS.get(`q${glued[2] ?? ''}`);
    text = text.slice(glued[0].length);
  }
  const degrees = text.endsWith('°');
  if (degrees) text = text.slice(0, -1);
  const unit = /\d$/.test(text.slice(0, -1)) ? UNITS.get(text.slice(-1)) : undefined;
  if (unit) text = text.slice(0, -1);
  const scientific = SCIENTIFIC.exec(text);
  if (scientific) {
    const [, sign = '', mantissa = '1', superscripts = ''] = scientific;
    const exponent = superscripts
      .replace(/[⁰¹²³⁴⁵⁶⁷⁸⁹]/g, (d) => String(SUPERSCRIPTS.indexOf(d)))
      .replace('⁻', '-')
      .replace('⁺', '+');
    text = `${sign}${mantissa}e${exponent}`;
  }
  return NUMBER.test(text) ? { text, label, unit, degrees } : undefined;
}

/** For each '(' the index of its ')' on the same line and back, -1 where there is none. */
function pairedBrackets(text: string): Int32Array {
  const partner = new Int32Array(text.length).fill(-1);
  let open: number[] = [];
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (c === '\n') open = [];
    else if (c === '(') open.push(i);
    else if (c === ')') {
      const match = open.pop();
      if (match !== undefined) {
        partner[match] = i;
        partner[i] = match;
      }
    }
  }
  return partner;
}

/** Where the word that ends at `end` starts (`end` if none does). */
function wordBefore(chars: readonly string[], end: number): number {
  let start = end;
  while (start > 0 && !/[\s,;()[\]{}⟨⟩=:]/.test(chars[start - 1] as string)) start--;
  return start;
}

function isLabelWord(word: string): boolean {
  return LABELS.has(word.toLowerCase());
}

/**
 * `text` with what a readout prints around its numbers blanked out (spaces, so positions stay
 * those of the text): a name and its '=' or ':' ("q =", "slerp(p, q; 0,500) =", "Vetor de rotação
 * θ a =", "Ângulos de Euler:"), a remark in parentheses ("(para θ = 1,00·10⁻⁴ rad)") and words
 * before the first number ("convenção intrínseca ZYX("). Component labels (w:, x =, q0=, α =) stay,
 * for the scanner. Notes a convention named there (XYZ, zyx) and a rotation vector ("θ a").
 */
function decorations(text: string): { masked: string; hints: Hints } {
  const chars = text.split(''); // UTF-16 units, as the scanner indexes
  const hints: Hints = { sequence: undefined, rotationVector: false };
  const partner = pairedBrackets(text);
  // Nothing is blanked twice: a name's walk back stops where the last blank ended.
  let floor = 0;
  const blank = (from: number, to: number) => {
    const said = chars.slice(from, to).join('');
    for (const word of said.split(/[^A-Za-z]+/)) if (isEulerSequence(word)) hints.sequence = word;
    if (/rota(?:ção|tion)\s+vector|vetor\s+de\s+rota|θ\s*a\s*[=:]?\s*$/i.test(said))
      hints.rotationVector = true;
    for (let i = from; i < to; i++) if (chars[i] !== '\n') chars[i] = ' ';
    floor = Math.max(floor, to);
  };
  // Remarks: "(" after a space or a line's start, then a word that is not a number or label.
  for (const match of text.matchAll(/(?<=^|\s)\((?=\s*[^\s\d.+\-−(⟨[{])/gmu)) {
    const word = /^\(\s*([^\s,;()=:]+)/.exec(text.slice(match.index))?.[1] ?? '';
    if (isLabelWord(word) || readNumber(word)) continue;
    const end = partner[match.index] ?? -1;
    if (end > 0) blank(match.index, end + 1);
  }
  // Names before '=' or ':'; a ':' right after a number starts a remark, to the line's end
  // ("0,5000 + 0,5000i + 0,5000j − 0,5000k: 120,0° em torno de (…)").
  for (let mark = 0; mark < chars.length; mark++) {
    if (!LABEL_MARKS.has(chars[mark] as string)) continue;
    if (chars[mark] === ':' && readNumber(chars.slice(wordBefore(chars, mark), mark).join(''))) {
      const end = chars.indexOf('\n', mark);
      blank(mark, end < 0 ? chars.length : end);
      continue;
    }
    let start = mark;
    while (start > floor && chars[start - 1] === ' ') start--;
    if (chars[start - 1] === ')') {
      const open = partner[start - 1] ?? -1;
      if (open < floor) continue;
      start = open;
    }
    // The words before it back to a number, a separator that ends a value, or the line's start.
    while (start > floor) {
      const wordStart = Math.max(floor, wordBefore(chars, start));
      const word = chars.slice(wordStart, start).join('');
      if (word !== '' && readNumber(word)) break;
      if (word === '' && chars[start - 1] !== ' ') break;
      start = wordStart;
      while (start > floor && chars[start - 1] === ' ') start--;
    }
    const name = chars.slice(start, mark).join('').trim();
    if (name === '' || isLabelWord(name)) continue;
    blank(start, mark + 1);
  }
  // Words before the first number.
  const masked = chars.join('');
  for (const match of masked.matchAll(/[^\s,;()[\]{}⟨⟩:=]+/g)) {
    const word = match[0];
    const lower = word.toLowerCase();
    // Prose has no digits; a label, a wrapper's name or a sign starts what the scanner reads.
    if (/\d/.test(word) || NON_FINITE.test(word) || IGNORED.has(lower) || LABELS.has(lower)) break;
    if (/^[+\-\u2212]+$/.test(word)) break;
    blank(match.index, match.index + word.length);
  }
  return { masked: chars.join(''), hints };
}

/**
 * The numbers of `masked` (the text with its decorations blanked). Words are read from `original`
 * at the same positions, so a message quotes what the reader typed.
 */
function scan(masked: string, original: string, decimalCommas: boolean): Scan {
  const numbers: NumberToken[] = [];
  let bad: Scan['bad'];
  let labelError: Bilingual | undefined;
  let radians = false;
  let pendingLabel: { name: string; component: Component } | undefined;
  let pendingSign: { negative: boolean; start: number; word: string } | undefined;
  let gapStart: number | undefined = 0; // undefined once a non-number word breaks the run
  const separates = (i: number) => {
    const c = masked[i] as string;
    if (c === ',' && decimalCommas)
      return !(/\d/.test(masked[i - 1] ?? '') && /\d/.test(masked[i + 1] ?? ''));
    return isSpace(c) || SEPARATORS.has(c) || LABEL_MARKS.has(c);
  };
  let i = 0;
  while (i < masked.length) {
    if (separates(i)) {
      i++;
      continue;
    }
    const start = i;
    while (i < masked.length && !separates(i)) i++;
    const word = original.slice(start, i);
    const normalized = word.replace(/\u2212/g, '-');
    const lower = normalized.toLowerCase();
    const read = readNumber(word);
    if (read) {
      const value = Number(read.text) * (pendingSign?.negative ? -1 : 1);
      pendingSign = undefined;
      if (!Number.isFinite(value)) {
        bad ??= { position: positionOf(original, start, word), nonFinite: true };
      } else {
        const gap =
          gapStart === undefined || numbers.length === 0
            ? undefined
            : masked.slice(gapStart, start);
        const label = read.label ?? pendingLabel?.component;
        if (read.label && read.unit && read.label !== read.unit)
          labelError ??= {
            pt: `${shown(word)} tem dois nomes de componente diferentes.`,
            en: `${shown(word)} names two different components.`,
          };
        numbers.push({
          value: value + 0,
          text: read.text,
          gap,
          label,
          labelName: read.label ? word : pendingLabel?.name,
          unit: read.unit,
          degrees: read.degrees,
          radians: false,
        });
        pendingLabel = undefined;
      }
      gapStart = i;
      continue;
    }
    if (pendingSign)
      bad ??= {
        position: positionOf(original, pendingSign.start, pendingSign.word),
        nonFinite: false,
      };
    // A sign standing alone, as in "0,500 − 2,000j": it belongs to the next number.
    if (normalized === '-' || normalized === '+') {
      pendingSign = { negative: normalized === '-', start, word };
      continue;
    }
    gapStart = undefined;
    let j = i;
    while (j < masked.length && isSpace(masked[j] as string)) j++;
    const marked = LABEL_MARKS.has(masked[j] ?? '');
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
      if (lower === 'rad') {
        radians = true;
        const last = numbers[numbers.length - 1];
        if (last) last.radians = true;
      }
      if (TYPED_ARRAY.test(lower)) {
        const length = LENGTH_AFTER_TYPED_ARRAY.exec(masked.slice(i));
        if (length) i += length[0].length;
      }
      continue;
    }
    bad ??= { position: positionOf(original, start, word), nonFinite: NON_FINITE.test(normalized) };
  }
  if (pendingSign)
    bad ??= {
      position: positionOf(original, pendingSign.start, pendingSign.word),
      nonFinite: false,
    };
  if (pendingLabel)
    labelError ??= {
      pt: `O rótulo "${pendingLabel.name}" não tem número depois dele.`,
      en: `The label "${pendingLabel.name}" has no number after it.`,
    };
  return { numbers, bad, labelError, radians };
}

/* ---------------------------------------------------------------------------------------------- */
/* Messages                                                                                        */

const EXPECTED = { pt: 'esperava 3, 4, 9 ou 16', en: 'expected 3, 4, 9 or 16' };
const DECIMAL_COMMA_HINT: Bilingual = {
  pt: ' Se as vírgulas são decimais (0,5), separe os números com espaços ou ponto e vírgula.',
  en: ' If the commas are decimal commas (0,5), separate the numbers with spaces or semicolons.',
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

function labelled(numbers: NumberToken[], hints: Hints, radians: boolean): PasteResult {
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
      // x, y, z name a vector's components; α, β, γ three Euler angles.
      const greek = numbers.some((n) => n.labelName !== undefined && /[αβγ]/.test(n.labelName));
      return euler([x, y, z], numbers, hints, radians, !greek);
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

function parse(text: string): PasteResult {
  const decimalCommas = usesDecimalCommas(text);
  const { masked, hints } = decorations(text);
  const { numbers, bad, labelError, radians } = scan(masked, text, decimalCommas);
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

  // "0,5 0,5,0": a comma tight between two integers, and numbers on one line split only by spaces.
  const tightComma = numbers.some(
    (n, k) =>
      n.gap === ',' && /^\d+$/.test(n.text) && /^[+-]?\d+$/.test(numbers[k - 1]?.text ?? ''),
  );
  const spacesOnly = numbers.some((n) => n.gap !== undefined && /^[ \t]+$/.test(n.gap));
  if (tightComma && spacesOnly)
    return error(
      {
        pt: 'Parece haver vírgulas decimais (como em 0,5) junto com vírgulas que separam números. Escreva 0,5 ou 0.5 e separe os números com espaços ou ponto e vírgula.',
        en: 'This looks like it mixes decimal commas (as in 0,5) with commas that separate numbers. Write 0,5 or 0.5 and separate the numbers with spaces or semicolons.',
      },
      found,
    );

  if (numbers.some((n) => n.unit !== undefined)) return quaternionTerms(numbers);
  if (numbers.some((n) => n.label !== undefined)) return labelled(numbers, hints, radians);

  const values = numbers.map((n) => n.value);
  const [a = 0, b = 0, c = 0, d = 0] = values;
  switch (found) {
    case 3:
      return euler([a, b, c], numbers, hints, radians, false);
    case 4:
      // "120,0°, eixo a = (0,300; 0,400; 0,866)" (or "2,094 rad, …"): an angle, then an axis.
      if (numbers.filter((n, k) => (n.degrees || n.radians) === (k === 0)).length === 4) {
        const units = numbers[0]?.degrees ? 'deg' : 'rad';
        return { kind: 'axis-angle', angle: a, units, axis: [b, c, d] };
      }
      return {
        kind: 'quaternion',
        values: [a, b, c, d],
        // ⟨q0, (q1, q2, q3)⟩ is the lecture's, scalar first; vec4 is GLSL's, scalar last.
        order: masked.includes('⟨') ? 'wxyz' : /\bvec4\b/i.test(masked) ? 'xyzw' : 'ambiguous',
      };
    case 9:
      return { kind: 'matrix3', ...matrix3Info(values) };
    case 16:
      return matrix4(values);
    default:
      return error(countMessage(found, tightComma), found);
  }
}

/** Three numbers, with what the text said about them: units, convention, a rotation vector. */
function euler(
  values: [number, number, number],
  numbers: readonly NumberToken[],
  hints: Hints,
  radians: boolean,
  labelledXyz: boolean,
): PasteResult {
  const degrees = numbers.some((n) => n.degrees);
  const units = degrees ? 'deg' : radians ? 'rad' : undefined;
  const vector = labelledXyz || hints.rotationVector;
  return {
    kind: 'euler-or-rotation-vector',
    values,
    ...(units ? { units } : {}),
    ...(hints.sequence && !vector ? { sequence: hints.sequence } : {}),
    ...(vector ? { rotationVector: true } : {}),
  };
}

/** "q0 + q1 i + q2 j + q3 k": the number without a unit is the scalar. */
function quaternionTerms(numbers: readonly NumberToken[]): PasteResult {
  const components = numbers.map((n) => n.unit ?? n.label ?? 'w');
  const value = (c: Component) => numbers[components.indexOf(c)]?.value ?? 0;
  if (
    numbers.length !== 4 ||
    (['w', 'x', 'y', 'z'] as const).some((c) => components.filter((d) => d === c).length !== 1)
  )
    return error(
      {
        pt: 'Um quatérnio escrito como q0 + q1 i + q2 j + q3 k precisa de um número sem unidade e de um com i, um com j e um com k.',
        en: 'A quaternion written as q0 + q1 i + q2 j + q3 k needs one number with no unit and one each with i, j and k.',
      },
      numbers.length,
    );
  return {
    kind: 'quaternion',
    values: [value('w'), value('x'), value('y'), value('z')],
    order: 'wxyz',
  };
}
