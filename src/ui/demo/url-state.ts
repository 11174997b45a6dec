/**
 * Typed, validated query-string state for the demos: a schema of fields, each with a default, is
 * read from `location.search` (`parse`) and written back (`serialize`). Pure: no DOM here (the one
 * DOM helper, `writeUrl`, is in url-state-dom.ts).
 *
 * Decisions, so every demo behaves alike:
 * - `parse` never throws and never returns NaN or ±Infinity. A missing, invalid or empty parameter
 *   gives the field's default; each problem is reported as a `Notice` with pt-BR and English text.
 * - A repeated key: the last occurrence wins, silently (the earlier ones are not even checked).
 * - The site-wide keys `lang`, `embed` and `units` (`RESERVED_KEYS`) are read by the shell, not by
 *   a schema (which may not define them); `parse` only reports a value the shell does not know
 *   (`lang=xx`), which the page ignores.
 * - Angles are radians in memory and degrees in the URL (whatever `units` says: that key only picks
 *   the units the page displays), written with at most 4 decimals. A hand-written value may carry a
 *   `deg`, `°` or `rad` suffix (`?alpha=1.5708rad`).
 * - `serialize` writes only the keys whose URL form differs from the default's, in schema order, so
 *   the output is short and stable; `''` when everything is at its default. No leading `?`.
 * - URL forms are canonical: numbers without trailing zeros, `-0` as `0`, booleans as `1`/`0`,
 *   vectors and quaternions as comma-separated components (commas left unescaped).
 * - Numbers: plain decimal or exponent notation (`1.5`, `-2`, `.5`, `1e-3`); not `NaN`, `Infinity`,
 *   hex or decimal commas. Out-of-range values are clamped, with a 'clamped' notice.
 */
import { normalizeQuat } from '../../math/quat';
import type { Bilingual } from '../shell/bilingual';
import { ANGLE_LIMIT_RADIANS, superscript } from '../format/format';
import { RESERVED_KEYS, type ReservedKey } from '../shell/reserved-keys';

export type { Bilingual };

export { RESERVED_KEYS, type ReservedKey } from '../shell/reserved-keys';

export type NoticeKind = 'unknown' | 'invalid' | 'clamped' | 'normalized';

export interface Notice {
  readonly key: string;
  readonly kind: NoticeKind;
  /** The value as it came in the URL (decoded). */
  readonly raw: string;
  readonly message: Bilingual;
}

/** What a field makes of one raw URL value. */
export type Decoded<T> =
  | { readonly ok: true; readonly value: T }
  | {
      readonly ok: true;
      readonly value: T;
      readonly kind: 'clamped' | 'normalized';
      readonly message: Bilingual;
    }
  | { readonly ok: false; readonly message: Bilingual };

export type FieldType =
  | 'number'
  | 'angle'
  | 'integer'
  | 'boolean'
  | 'choice'
  | 'subset'
  | 'quaternion'
  | 'vector3'
  | 'direction'
  | 'sequence'
  | 'complex'
  | 'list'
  /** A page's own text field (its decode and encode written by the page). */
  | 'text';

export interface Field<T> {
  readonly type: FieldType;
  readonly default: T;
  /** Reads a raw (already percent-decoded) URL value; never throws. */
  decode(raw: string, key: string): Decoded<T>;
  /** The canonical URL form; a value that is not valid for the field is written as the default. */
  encode(value: T): string;
  /** A number's or an angle's bounds (radians for an angle), for the controls bound to it. */
  readonly range?: { readonly min: number; readonly max: number; readonly step?: number };
}

// Method syntax in `Field` makes it bivariant in T, so any Field<T> fits here.
export type Schema = Readonly<Record<string, Field<unknown>>>;
export type FieldValue<F> = F extends Field<infer T> ? T : never;
export type Values<S extends Schema> = { readonly [K in keyof S]: FieldValue<S[K]> };

export interface ParseResult<S extends Schema> {
  readonly values: Values<S>;
  /** In the order the parameters appear in the query string. */
  readonly notices: Notice[];
}

export interface UrlState<S extends Schema> {
  readonly schema: S;
  readonly defaults: Values<S>;
  /** `search` with or without the leading `?` (a `#…` tail is ignored). Never throws. */
  parse(search: string): ParseResult<S>;
  /** `key=value&…` for the non-default values (missing keys count as default); no leading `?`. */
  serialize(values: Partial<Values<S>>): string;
}

export type Vec3Tuple = readonly [number, number, number];
export type QuatTuple = readonly [number, number, number, number];
/** A complex number a + bi as [a, b]. */
export type ComplexTuple = readonly [number, number];

/* ---------------------------------------------------------------------------------------------- */
/* Numbers and their text                                                                          */

const NUMBER = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?$/;
const DECIMAL_COMMA = /^[+-]?\d+,\d+$/;

type NumberRead = { readonly ok: true; readonly value: number } | { readonly ok: false };

/** A finite number in plain or exponent notation (surrounding spaces allowed), -0 read as 0. */
function readNumber(raw: string): NumberRead {
  // The typographic minus too, as the lesson prints its numbers (−45).
  const text = raw.trim().replace(/\u2212/g, '-');
  if (!NUMBER.test(text)) return { ok: false };
  const value = Number(text);
  return Number.isFinite(value) ? { ok: true, value: value + 0 } : { ok: false };
}

/** x with at most `decimals` decimals, no trailing zeros, no `-0`. */
function formatDecimal(x: number, decimals: number): string {
  if (!Number.isFinite(x)) return '0';
  if (Math.abs(x) >= 1e21) return String(x);
  let text = x.toFixed(decimals);
  if (text.includes('.')) text = text.replace(/\.?0+$/, '');
  return text === '-0' ? '0' : text;
}

/** The shortest text that reads back as exactly x (`String`), `-0` as `0`. */
function formatExact(x: number): string {
  return Number.isFinite(x) ? String(x + 0) : '0';
}

/** How many decimals a step such as 0.25 or 1e-3 has (capped at 20). */
function decimalsOf(step: number): number {
  if (!(step > 0) || !Number.isFinite(step)) return 20;
  const [mantissa = '', exponent = '0'] = String(step).split('e');
  const fraction = mantissa.split('.')[1] ?? '';
  return Math.min(20, Math.max(0, fraction.length - Number(exponent)));
}

/**
 * A number for a message, 6 significant digits; pt-BR with a decimal comma; where JavaScript writes
 * an exponent (10²¹ and up, under 10⁻⁶) in the site's notation, "1.5·10³⁰⁸", not "1.5e+308".
 */
function show(x: number): Bilingual {
  let en = Number.isFinite(x) ? String(Number(x.toPrecision(6)) + 0) : String(x);
  const [mantissa, exponent] = en.split('e');
  if (exponent !== undefined) en = `${mantissa}·10${superscript(Number(exponent))}`;
  return { pt: en.replace('.', ','), en };
}

/** Long raw values are cut in messages (the notice's `raw` keeps all of it). */
function quote(raw: string): string {
  const chars = Array.from(raw);
  return JSON.stringify(chars.length > 40 ? `${chars.slice(0, 40).join('')}…` : raw);
}

function clamp(x: number, min: number, max: number): number {
  return x < min ? min : x > max ? max : x;
}

function rangeText(min: number, max: number, unit = ''): Bilingual | undefined {
  const a = show(min),
    b = show(max);
  if (Number.isFinite(min) && Number.isFinite(max))
    return {
      pt: `entre ${a.pt}${unit} e ${b.pt}${unit}`,
      en: `between ${a.en}${unit} and ${b.en}${unit}`,
    };
  if (Number.isFinite(min))
    return { pt: `de no mínimo ${a.pt}${unit}`, en: `at least ${a.en}${unit}` };
  if (Number.isFinite(max))
    return { pt: `de no máximo ${b.pt}${unit}`, en: `at most ${b.en}${unit}` };
  return undefined;
}

function withRange(what: Bilingual, range: Bilingual | undefined): Bilingual {
  return range ? { pt: `${what.pt} ${range.pt}`, en: `${what.en} ${range.en}` } : what;
}

/* ---------------------------------------------------------------------------------------------- */
/* Messages                                                                                        */

/** "The value "x" of parameter "k" is not valid" (or "… is empty"), without a full stop. */
function invalidHead(raw: string, key: string): Bilingual {
  return raw.trim() === ''
    ? { pt: `O parâmetro "${key}" está vazio`, en: `The parameter "${key}" is empty` }
    : {
        pt: `O valor ${quote(raw)} do parâmetro "${key}" não é válido`,
        en: `The value ${quote(raw)} of parameter "${key}" is not valid`,
      };
}

function invalid(
  raw: string,
  key: string,
  expected: Bilingual,
  fallback: string,
  extra?: Bilingual,
): Decoded<never> {
  const head = invalidHead(raw, key);
  const hint =
    extra ??
    (DECIMAL_COMMA.test(raw.trim())
      ? {
          pt: ' Use ponto como separador decimal (1.5, não 1,5).',
          en: ' Use a dot as the decimal separator (1.5, not 1,5).',
        }
      : { pt: '', en: '' });
  // The default in the address's own syntax, its long decimals cut to 6 significant digits.
  const shownDefault = fallback.replace(/\d*\.\d{7,}/g, (x) =>
    String(Number(Number(x).toPrecision(6))),
  );
  return {
    ok: false,
    message: {
      pt: `${head.pt}: esperava ${expected.pt}. Usei o valor padrão (${shownDefault}).${hint.pt}`,
      en: `${head.en}: expected ${expected.en}. Using the default (${shownDefault}).${hint.en}`,
    },
  };
}

function clampedMessage(raw: string, key: string, range: Bilingual, result: Bilingual): Bilingual {
  return {
    pt: `O valor ${quote(raw)} do parâmetro "${key}" está fora do intervalo (${range.pt}) e foi ajustado para ${result.pt}.`,
    en: `The value ${quote(raw)} of parameter "${key}" is out of range (${range.en}) and was clamped to ${result.en}.`,
  };
}

function unknownMessage(key: string): Bilingual {
  const name = quote(key);
  return {
    pt: `O parâmetro ${name} não é conhecido e foi ignorado.`,
    en: `The parameter ${name} is not known and was ignored.`,
  };
}

/* ---------------------------------------------------------------------------------------------- */
/* Fields                                                                                          */

function checkBounds(min: number, max: number, what: string): void {
  if (Number.isNaN(min) || Number.isNaN(max) || min > max)
    throw new RangeError(`${what}: min (${min}) must not exceed max (${max}).`);
}

function checkDefault(ok: boolean, what: string, value: unknown): void {
  if (!ok) throw new RangeError(`${what}: the default ${JSON.stringify(value)} is not valid.`);
}

function scalarField(
  type: 'number' | 'integer',
  options: { min: number; max: number; default: number; step?: number },
): Field<number> {
  const { min, max, step } = options;
  checkBounds(min, max, type);
  const integer = type === 'integer';
  const lo = integer ? Math.ceil(min) : min;
  const hi = integer ? Math.floor(max) : max;
  const valid = (x: unknown): x is number =>
    typeof x === 'number' &&
    Number.isFinite(x) &&
    x >= lo &&
    x <= hi &&
    (!integer || Number.isInteger(x));
  checkDefault(valid(options.default), type, options.default);
  const fallback = options.default;
  const decimals = step === undefined || integer ? undefined : decimalsOf(step);
  const format = (x: number) =>
    decimals === undefined ? formatExact(x) : formatDecimal(x, decimals);
  const range = rangeText(lo, hi);
  const expected = withRange(
    integer
      ? { pt: 'um número inteiro', en: 'a whole number' }
      : { pt: 'um número', en: 'a number' },
    range,
  );
  return {
    type,
    default: fallback,
    range: step === undefined ? { min: lo, max: hi } : { min: lo, max: hi, step },
    decode(raw, key) {
      const read = readNumber(raw);
      if (!read.ok || (integer && !Number.isInteger(read.value)))
        return invalid(raw, key, expected, format(fallback));
      const value = clamp(read.value, lo, hi);
      if (value === read.value || !range) return { ok: true, value };
      return {
        ok: true,
        value,
        kind: 'clamped',
        message: clampedMessage(raw, key, range, show(value)),
      };
    },
    encode(value) {
      return format(valid(value) ? value : fallback);
    },
  };
}

/** A real number in [min, max]; with `step`, written with as many decimals as the step has. */
export function number(options: {
  min: number;
  max: number;
  default: number;
  step?: number;
}): Field<number> {
  return scalarField('number', options);
}

/** A whole number in [min, max]; `2.5` is invalid (not rounded), `2.0` and `2e3` are fine. */
export function integer(options: { min: number; max: number; default: number }): Field<number> {
  return scalarField('integer', options);
}

const DEG = 180 / Math.PI;
const RAD = Math.PI / 180;
const ANGLE = /^(.*?)\s*(deg|°|rad)?$/i;

/**
 * An angle: radians in memory (`default`, `min`, `max` in radians too), degrees in the URL with at
 * most 4 decimals. Without min/max, within 1000 turns either way, as a typed angle (format.ts).
 */
export function angle(options: { default: number; min?: number; max?: number }): Field<number> {
  const min = options.min ?? -ANGLE_LIMIT_RADIANS;
  const max = options.max ?? ANGLE_LIMIT_RADIANS;
  checkBounds(min, max, 'angle');
  const valid = (x: unknown): x is number =>
    typeof x === 'number' && Number.isFinite(x) && x >= min && x <= max && Number.isFinite(x * DEG);
  checkDefault(valid(options.default), 'angle', options.default);
  const fallback = options.default;
  const format = (x: number) => formatDecimal(x * DEG, 4);
  const range = rangeText(min * DEG, max * DEG, '°');
  const expected = withRange({ pt: 'um ângulo em graus', en: 'an angle in degrees' }, range);
  const degrees = (x: number): Bilingual => {
    const text = show(x * DEG);
    return { pt: `${text.pt}°`, en: `${text.en}°` };
  };
  return {
    type: 'angle',
    default: fallback,
    range: { min, max },
    decode(raw, key) {
      const match = ANGLE.exec(raw.trim());
      const read = readNumber(match?.[1] ?? '');
      const radians = match?.[2]?.toLowerCase() === 'rad';
      const inRadians = read.ok ? (radians ? read.value : read.value * RAD) : NaN;
      if (!read.ok || !Number.isFinite(inRadians) || !Number.isFinite(inRadians * DEG))
        return invalid(raw, key, expected, `${format(fallback)}°`);
      const value = clamp(inRadians, min, max);
      // 180° read as radians may overshoot π by an ulp: clamp that silently.
      if (Math.abs(value - inRadians) <= 1e-9 * Math.max(1, Math.abs(value)) || !range)
        return { ok: true, value };
      return {
        ok: true,
        value,
        kind: 'clamped',
        message: clampedMessage(raw, key, range, degrees(value)),
      };
    },
    encode(value) {
      return format(valid(value) ? value : fallback);
    },
  };
}

const TRUE = new Set(['1', 'true']);
const FALSE = new Set(['0', 'false']);

/** `1`/`true` or `0`/`false` (any case) in the URL, written `1`/`0`. */
export function boolean(options: { default: boolean }): Field<boolean> {
  const fallback = options.default;
  const expected = { pt: '1, 0, true ou false', en: '1, 0, true or false' };
  return {
    type: 'boolean',
    default: fallback,
    decode(raw, key) {
      const text = raw.trim().toLowerCase();
      if (TRUE.has(text)) return { ok: true, value: true };
      if (FALSE.has(text)) return { ok: true, value: false };
      return invalid(raw, key, expected, fallback ? '1' : '0');
    },
    encode(value) {
      return (typeof value === 'boolean' ? value : fallback) ? '1' : '0';
    },
  };
}

/** " Case matters (did you mean …?)" when typed values match allowed ones but for case. */
function caseHint(
  values: readonly string[],
  typed: readonly string[],
  joiner: Bilingual,
): Bilingual | undefined {
  const folded = typed.flatMap((u) => values.filter((v) => v.toLowerCase() === u.toLowerCase()));
  return folded.length > 0
    ? {
        pt: ` Maiúsculas e minúsculas contam (talvez ${folded.join(joiner.pt)}?).`,
        en: ` Case matters (did you mean ${folded.join(joiner.en)}?).`,
      }
    : undefined;
}

/** One of a fixed list of strings, matched exactly (case matters: Euler 'XYZ' is not 'xyz'). */
export function choice<const V extends readonly string[]>(
  values: V,
  defaultValue: V[number],
): Field<V[number]> {
  const allowed = new Set<string>(values);
  checkDefault(allowed.has(defaultValue), 'choice', defaultValue);
  const list = values.length <= 30 ? values.join(', ') : `${values.slice(0, 30).join(', ')}, …`;
  const expected = { pt: `um destes valores: ${list}`, en: `one of: ${list}` };
  const isAllowed = (x: unknown): x is V[number] => typeof x === 'string' && allowed.has(x);
  return {
    type: 'choice',
    default: defaultValue,
    decode(raw, key) {
      const text = raw.trim();
      if (isAllowed(text)) return { ok: true, value: text };
      const hint = caseHint(values, [text], { pt: ' ou ', en: ' or ' });
      return invalid(raw, key, expected, defaultValue, hint);
    },
    encode(value) {
      return isAllowed(value) ? value : defaultValue;
    },
  };
}

/**
 * Some of a fixed list of strings (which paths are shown, say): comma-separated in the URL, each
 * matched exactly, written in the list's order without repeats; an empty value is the empty set.
 * An unknown item makes the whole value invalid (the default is used), so a typo is never dropped
 * silently.
 */
export function subset<const V extends readonly string[]>(
  values: V,
  defaultValue: readonly V[number][],
): Field<readonly V[number][]> {
  const allowed = new Set<string>(values);
  const isAllowed = (x: unknown): x is V[number] => typeof x === 'string' && allowed.has(x);
  const valid = (x: unknown): x is readonly V[number][] => Array.isArray(x) && x.every(isAllowed);
  checkDefault(valid(defaultValue), 'subset', defaultValue);
  const inOrder = (items: readonly V[number][]): readonly V[number][] =>
    values.filter((v) => items.includes(v));
  const fallback = inOrder(defaultValue);
  const format = (items: readonly V[number][]) => inOrder(items).join(',');
  const expected = {
    pt: `valores separados por vírgulas dentre: ${values.join(', ')}`,
    en: `comma-separated values among: ${values.join(', ')}`,
  };
  return {
    type: 'subset',
    default: fallback,
    decode(raw, key) {
      const text = raw.trim();
      if (text === '') return { ok: true, value: [] };
      const items = text.split(',').map((item) => item.trim());
      const unknown = items.filter((item) => !isAllowed(item));
      if (unknown.length > 0) {
        const hint = caseHint(values, unknown, { pt: ', ', en: ', ' });
        return invalid(raw, key, expected, format(fallback) || '∅', hint);
      }
      return { ok: true, value: inOrder(items as V[number][]) };
    },
    encode(value) {
      return format(valid(value) ? value : fallback);
    },
  };
}

/** Comma-separated finite numbers, exactly `count` of them. */
function readComponents(raw: string, count: number): number[] | undefined {
  const parts = raw.split(',');
  if (parts.length !== count) return undefined;
  const out: number[] = [];
  for (const part of parts) {
    const read = readNumber(part);
    if (!read.ok) return undefined;
    out.push(read.value);
  }
  return out;
}

function isFiniteTuple(x: unknown, count: number): x is readonly number[] {
  if (typeof x !== 'object' || x === null) return false;
  const list = x as ArrayLike<unknown>;
  if (list.length !== count) return false;
  for (let i = 0; i < count; i++) {
    const c = list[i];
    if (typeof c !== 'number' || !Number.isFinite(c)) return false;
  }
  return true;
}

const QUAT_DECIMALS = 6;
/** |q| this close to 1 is normalized silently (6 written decimals leave up to ~1e-6). */
const UNIT_TOLERANCE = 1e-5;

function unitTuple(q: readonly number[]): QuatTuple | undefined {
  const out = new Float64Array(4);
  const x = q[0] ?? 0,
    y = q[1] ?? 0,
    z = q[2] ?? 0,
    w = q[3] ?? 0;
  if (x === 0 && y === 0 && z === 0 && w === 0) return undefined;
  normalizeQuat(out, [x, y, z, w]);
  const [a = 0, b = 0, c = 0, d = 1] = out;
  const tuple = [a + 0, b + 0, c + 0, d + 0] as const;
  return tuple.every(Number.isFinite) ? tuple : undefined;
}

/**
 * A rotation quaternion [x, y, z, w] (the site's order), `x,y,z,w` in the URL with 6 decimals
 * (or `decimals`, for a state that must come back to within less than 1e-6).
 * Read values are normalized (a 'normalized' notice unless |q| was within 1e-5 of 1); the zero
 * quaternion is invalid. The sign is kept (q and −q stay distinct in the URL).
 *
 * With `unit: false`, any quaternion (for the algebra slides): kept as read, zero included, each
 * component clamped to [min, max] (default ±1e6) with a 'clamped' notice.
 */
export function quaternion(options: {
  default: QuatTuple;
  unit?: boolean;
  decimals?: number;
  min?: number;
  max?: number;
}): Field<QuatTuple> {
  checkDefault(isFiniteTuple(options.default, 4), 'quaternion', options.default);
  if (options.unit === false) return anyQuaternion(options);
  return unitField({
    type: 'quaternion',
    count: 4,
    default: options.default,
    decimals: options.decimals ?? QUAT_DECIMALS,
    unit: unitTuple,
    expected: {
      pt: 'quatro números x,y,z,w separados por vírgulas',
      en: 'four comma-separated numbers x,y,z,w',
    },
    zero: {
      pt: ' O quatérnio zero não representa nenhuma rotação.',
      en: ' The zero quaternion is not a rotation.',
    },
    normalized: (raw, key, length) => ({
      pt: `O quatérnio ${quote(raw)} do parâmetro "${key}" não tinha norma 1 (tinha ${show(length).pt}) e foi normalizado.`,
      en: `The quaternion ${quote(raw)} of parameter "${key}" did not have unit length (it had ${show(length).en}) and was normalized.`,
    }),
    defaultError: 'quaternion: the default must not be the zero quaternion.',
  });
}

/**
 * A direction (a unit 3-vector, such as a rotation axis), `x,y,z` in the URL with 6 decimals. Read
 * values are normalized (a 'normalized' notice unless the length was within 1e-5 of 1); the zero
 * vector is invalid.
 */
export function direction(options: { default: Vec3Tuple }): Field<Vec3Tuple> {
  checkDefault(isFiniteTuple(options.default, 3), 'direction', options.default);
  return unitField({
    type: 'direction',
    count: 3,
    default: options.default,
    decimals: QUAT_DECIMALS,
    unit: (v: readonly number[]): Vec3Tuple | undefined => {
      const [x = 0, y = 0, z = 0] = v;
      const length = Math.hypot(x, y, z);
      if (!(length > 0) || !Number.isFinite(length)) return undefined;
      return [x / length + 0, y / length + 0, z / length + 0];
    },
    expected: {
      pt: 'três números x,y,z separados por vírgulas, não todos zero',
      en: 'three comma-separated numbers x,y,z, not all zero',
    },
    zero: { pt: ' O vetor nulo não tem direção.', en: ' The zero vector has no direction.' },
    normalized: (raw, key, length) => ({
      pt: `A direção ${quote(raw)} do parâmetro "${key}" não tinha comprimento 1 (tinha ${show(length).pt}) e foi normalizada.`,
      en: `The direction ${quote(raw)} of parameter "${key}" did not have unit length (it had ${show(length).en}) and was normalized.`,
    }),
    defaultError: 'direction: the default must not be the zero vector.',
  });
}

/**
 * A field of `count` numbers kept at unit length: read values are normalized (a 'normalized'
 * notice unless the length was within 1e-5 of 1) and the zero tuple is invalid. The quaternion and
 * direction fields differ only in their words and their count.
 */
function unitField<T extends readonly number[]>(spec: {
  type: 'quaternion' | 'direction';
  count: number;
  default: T;
  decimals: number;
  unit: (v: readonly number[]) => T | undefined;
  expected: Bilingual;
  zero: Bilingual;
  normalized: (raw: string, key: string, length: number) => Bilingual;
  defaultError: string;
}): Field<T> {
  const fallback = spec.unit(spec.default);
  if (!fallback) throw new RangeError(spec.defaultError);
  const format = (v: T) => v.map((c) => formatDecimal(c, spec.decimals)).join(',');
  return {
    type: spec.type,
    default: fallback,
    decode(raw, key) {
      const v = readComponents(raw, spec.count);
      if (!v) return invalid(raw, key, spec.expected, format(fallback));
      const value = spec.unit(v);
      if (!value) return invalid(raw, key, spec.expected, format(fallback), spec.zero);
      const length = Math.hypot(...v);
      if (Math.abs(length - 1) <= UNIT_TOLERANCE) return { ok: true, value };
      return { ok: true, value, kind: 'normalized', message: spec.normalized(raw, key, length) };
    },
    encode(value) {
      return format((isFiniteTuple(value, spec.count) && spec.unit(value)) || fallback);
    },
  };
}

/**
 * `quaternion({ unit: false })`: any four numbers x,y,z,w, each clamped to [min, max], written
 * exactly (the shortest text that reads back as the same number).
 */
function anyQuaternion(options: {
  default: QuatTuple;
  min?: number;
  max?: number;
}): Field<QuatTuple> {
  const { min = -1e6, max = 1e6 } = options;
  return tupleField('quaternion', 4, { ...options, min, max }, (range) => ({
    pt: `quatro números x,y,z,w separados por vírgulas${range ? `, cada um ${range.pt}` : ''}`,
    en: `four comma-separated numbers x,y,z,w${range ? `, each ${range.en}` : ''}`,
  }));
}

/**
 * A fixed count of numbers, comma-separated in the URL; each component clamped to [min, max]
 * (default unbounded). With `step`, written with as many decimals as the step has, else exactly.
 */
function tupleField<T extends readonly number[]>(
  type: 'vector3' | 'complex' | 'quaternion',
  count: number,
  options: { default: T; min?: number; max?: number; step?: number },
  describe: (range: Bilingual | undefined) => Bilingual,
): Field<T> {
  const min = options.min ?? -Infinity;
  const max = options.max ?? Infinity;
  checkBounds(min, max, type);
  const valid = (v: unknown): v is T =>
    isFiniteTuple(v, count) && v.every((c) => c >= min && c <= max);
  checkDefault(valid(options.default), type, options.default);
  const fallback = options.default.map((c) => c + 0) as unknown as T;
  const decimals = options.step === undefined ? undefined : decimalsOf(options.step);
  const one = (x: number) => (decimals === undefined ? formatExact(x) : formatDecimal(x, decimals));
  const format = (v: T) => v.map(one).join(',');
  const range = rangeText(min, max);
  const expected = describe(range);
  return {
    type,
    default: fallback,
    decode(raw, key) {
      const v = readComponents(raw, count);
      if (!v) return invalid(raw, key, expected, format(fallback));
      const value = v.map((c) => clamp(c, min, max)) as unknown as T;
      if (!range || value.every((c, i) => c === v[i])) return { ok: true, value };
      return {
        ok: true,
        value,
        kind: 'clamped',
        message: clampedMessage(raw, key, range, { pt: format(value), en: format(value) }),
      };
    },
    encode(value) {
      return format(valid(value) ? value : fallback);
    },
  };
}

/**
 * Three numbers, `x,y,z` in the URL; each component clamped to [min, max] (default unbounded).
 * With `step`, written with as many decimals as the step has, else exactly.
 */
export function vector3(options: {
  default: Vec3Tuple;
  min?: number;
  max?: number;
  step?: number;
}): Field<Vec3Tuple> {
  return tupleField('vector3', 3, options, (range) => ({
    pt: `três números x,y,z separados por vírgulas${range ? `, cada um ${range.pt}` : ''}`,
    en: `three comma-separated numbers x,y,z${range ? `, each ${range.en}` : ''}`,
  }));
}

/**
 * A complex number a + bi, `a,b` in the URL; each part clamped to [min, max] (default unbounded).
 * With `step`, written with as many decimals as the step has, else exactly.
 */
export function complex(options: {
  default: ComplexTuple;
  min?: number;
  max?: number;
  step?: number;
}): Field<ComplexTuple> {
  return tupleField('complex', 2, options, (range) => ({
    pt: `dois números a,b (para a + bi) separados por vírgula${range ? `, cada um ${range.pt}` : ''}`,
    en: `two comma-separated numbers a,b (for a + bi)${range ? `, each ${range.en}` : ''}`,
  }));
}

/**
 * A list of `minCount` to `maxCount` values of one field (the keys of an animation, say),
 * `;`-separated in the URL, each item read and written by `item`. An item the item field refuses,
 * a wrong count, or a list that breaks `rule` (times that must increase) makes the whole value
 * invalid, and the default is used: a list is never silently shortened. A clamped or normalized
 * item keeps its notice (the first one is reported).
 */
export function list<T>(
  item: Field<T>,
  options: {
    default: readonly T[];
    minCount: number;
    maxCount: number;
    /** What every item is, for messages ("a key: time,x,y,z,w"). */
    what: Bilingual;
    /** A check on the whole list: a message when it fails, null when it holds. */
    rule?: (items: readonly T[]) => Bilingual | null;
  },
): Field<readonly T[]> {
  const { minCount, maxCount, rule } = options;
  checkBounds(minCount, maxCount, 'list');
  const counted = (x: unknown): x is readonly T[] =>
    Array.isArray(x) && x.length >= minCount && x.length <= maxCount;
  const format = (items: readonly T[]) => items.map((v) => item.encode(v)).join(';');
  const read = (raw: string, key: string): Decoded<readonly T[]> => {
    const parts = raw.trim() === '' ? [] : raw.split(';');
    const expected: Bilingual = {
      pt: `de ${minCount} a ${maxCount} itens separados por ponto e vírgula, cada um ${options.what.pt}`,
      en: `${minCount} to ${maxCount} items separated by semicolons, each ${options.what.en}`,
    };
    const fallback = format(fallbackItems);
    if (parts.length < minCount || parts.length > maxCount)
      return invalid(raw, key, expected, fallback, {
        pt: ` O valor tinha ${parts.length} ${parts.length === 1 ? 'item' : 'itens'}.`,
        en: ` It had ${parts.length} ${parts.length === 1 ? 'item' : 'items'}.`,
      });
    const items: T[] = [];
    let note: { kind: 'clamped' | 'normalized'; message: Bilingual } | null = null;
    for (const [i, part] of parts.entries()) {
      const decoded = item.decode(part, `${key}[${i + 1}]`);
      if (!decoded.ok)
        return invalid(raw, key, expected, fallback, {
          pt: ` Item ${i + 1}: ${decoded.message.pt}`,
          en: ` Item ${i + 1}: ${decoded.message.en}`,
        });
      if ('kind' in decoded && !note) note = { kind: decoded.kind, message: decoded.message };
      items.push(decoded.value);
    }
    const broken = rule?.(items);
    if (broken)
      return invalid(raw, key, expected, fallback, { pt: ` ${broken.pt}`, en: ` ${broken.en}` });
    return note ? { ok: true, value: items, ...note } : { ok: true, value: items };
  };
  // The default as the item field writes and reads it, so the default is canonical too.
  const fallbackItems: readonly T[] = options.default.map((v) => settle(item, v));
  checkDefault(counted(fallbackItems) && !rule?.(fallbackItems), 'list', options.default);
  return {
    type: 'list',
    default: fallbackItems,
    decode: read,
    encode(value) {
      if (!counted(value)) return format(fallbackItems);
      const text = format(value);
      // Items the item field could not write come back as its default: check the rule again.
      const again = read(text, '');
      return again.ok ? text : format(fallbackItems);
    },
  };
}

/**
 * The value as a link gives it back, `decode(encode(value))`: a demo that stores this shows exactly
 * what a copied link reopens (an angle, say, goes through degrees with 4 decimals).
 */
export function settle<T>(field: Field<T>, value: T): T {
  const decoded = field.decode(field.encode(value), '');
  return decoded.ok ? decoded.value : field.default;
}

/* ---------------------------------------------------------------------------------------------- */
/* The state                                                                                       */

const RESERVED = new Set<string>(RESERVED_KEYS);

/** The values the site-wide keys take (preferences.ts, public/boot.js, shell.ts), and their words. */
const RESERVED_VALUES: Record<ReservedKey, readonly [readonly string[], Bilingual]> = {
  lang: [
    ['pt', 'en'],
    { pt: 'pt (português) ou en (inglês)', en: 'pt (Portuguese) or en (English)' },
  ],
  units: [
    ['deg', 'rad'],
    { pt: 'deg (graus) ou rad (radianos)', en: 'deg (degrees) or rad (radians)' },
  ],
  embed: [['1', '0'], { pt: '1 (embutida) ou 0', en: '1 (embedded) or 0' }],
};

/** A notice for a site-wide key whose value the site does not know, or null. */
function reservedNotice(key: ReservedKey, raw: string): Notice | null {
  const [values, expected] = RESERVED_VALUES[key];
  if (values.includes(raw)) return null;
  const head = invalidHead(raw, key);
  return {
    key,
    kind: 'invalid',
    raw,
    message: {
      pt: `${head.pt}: esperava ${expected.pt}. A página o ignora.`,
      en: `${head.en}: expected ${expected.en}. The page ignores it.`,
    },
  };
}

/**
 * Percent-encodes for a query string, leaving commas and semicolons (the list separator) readable;
 * lone surrogates become U+FFFD.
 */
export function encodeQueryComponent(text: string): string {
  const wellFormed = text.replace(
    /[\uD800-\uDBFF](?![\uDC00-\uDFFF])|(?<![\uD800-\uDBFF])[\uDC00-\uDFFF]/g,
    '\uFFFD',
  );
  return encodeURIComponent(wellFormed).replace(/%2C/gi, ',').replace(/%3B/gi, ';');
}

function entries(search: string): [string, string][] {
  try {
    const hash = search.indexOf('#');
    return [...new URLSearchParams(hash >= 0 ? search.slice(0, hash) : search)];
  } catch {
    return [];
  }
}

/**
 * The state of a demo. Throws (at definition time, a programming error) if a key is reserved or a
 * field's default is not valid for it.
 */
export function defineState<const S extends Schema>(
  schema: S & { readonly [K in ReservedKey]?: never },
): UrlState<S> {
  const keys = Object.keys(schema);
  for (const key of keys) {
    if (RESERVED.has(key))
      throw new RangeError(`defineState: "${key}" is reserved for the whole site.`);
  }
  const fieldOf = (key: string): Field<unknown> | undefined =>
    Object.hasOwn(schema, key) ? schema[key] : undefined;
  const defaults: Record<string, unknown> = {};
  const defaultText: Record<string, string> = {};
  for (const key of keys) {
    const field = fieldOf(key);
    if (!field) continue;
    defaults[key] = field.default;
    defaultText[key] = field.encode(field.default);
  }
  const frozenDefaults = Object.freeze({ ...defaults }) as Values<S>;

  return {
    schema,
    defaults: frozenDefaults,
    parse(search) {
      const values: Record<string, unknown> = { ...defaults };
      const notices: Notice[] = [];
      const last = new Map<string, string>();
      for (const [key, raw] of entries(typeof search === 'string' ? search : '')) {
        last.delete(key); // so that the notices follow the last occurrence's position
        last.set(key, raw);
      }
      for (const [key, raw] of last) {
        if (RESERVED.has(key)) {
          const notice = reservedNotice(key as ReservedKey, raw);
          if (notice) notices.push(notice);
          continue;
        }
        const field = fieldOf(key);
        if (!field) {
          notices.push({ key, kind: 'unknown', raw, message: unknownMessage(key) });
          continue;
        }
        let decoded: Decoded<unknown>;
        try {
          decoded = field.decode(raw, key);
        } catch {
          decoded = invalid(raw, key, { pt: 'outro valor', en: 'another value' }, 'padrão');
        }
        if (!decoded.ok) {
          notices.push({ key, kind: 'invalid', raw, message: decoded.message });
          continue;
        }
        values[key] = decoded.value;
        if ('kind' in decoded)
          notices.push({ key, kind: decoded.kind, raw, message: decoded.message });
      }
      return { values: values as Values<S>, notices };
    },
    serialize(values) {
      const parts: string[] = [];
      const given = values as Record<string, unknown>;
      for (const key of keys) {
        const field = fieldOf(key);
        if (!field || !Object.hasOwn(given, key) || given[key] === undefined) continue;
        let text: string;
        try {
          text = field.encode(given[key]);
        } catch {
          continue;
        }
        if (text === defaultText[key]) continue;
        parts.push(`${encodeQueryComponent(key)}=${encodeQueryComponent(text)}`);
      }
      return parts.join('&');
    },
  };
}

/**
 * The search string (`''` or `?…`) of a page showing `query` (from `serialize`): the reserved keys
 * of `currentSearch` (lang, embed, units) first, in their order, then the state. Everything else in
 * `currentSearch` (old state, unknown keys) is dropped.
 */
export function mergeSearch(
  currentSearch: string,
  query: string,
  keep: readonly string[] = RESERVED_KEYS,
): string {
  const kept = new Map<string, string>();
  for (const [key, value] of entries(currentSearch)) if (keep.includes(key)) kept.set(key, value);
  const parts = [...kept].map(
    ([key, value]) => `${encodeQueryComponent(key)}=${encodeQueryComponent(value)}`,
  );
  if (query !== '') parts.push(query);
  return parts.length > 0 ? `?${parts.join('&')}` : '';
}
