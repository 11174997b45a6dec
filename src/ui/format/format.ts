/**
 * Numbers as the reader sees them: in their language's notation (pt-BR writes 0,5; English 0.5),
 * angles in their chosen units. Typing accepts either decimal mark.
 */
import type { AngleUnits, Language } from '../shell/preferences';
import { getLanguage, getUnits } from '../shell/preferences';

/** A string of decimal digits plus one in its last place: "129" → "130", "99" → "100", "" → "1". */
function roundUp(digits: string): string {
  let i = digits.length - 1;
  while (i >= 0 && digits[i] === '9') i--;
  const bumped = i < 0 ? '1' : digits.slice(0, i) + String(Number(digits[i]) + 1);
  return bumped + '0'.repeat(digits.length - 1 - i);
}

/**
 * `magnitude` (≥ 0) with exactly `digits` decimals and a '.' mark, rounded half away from zero on
 * the shortest decimal that reads back as the number, as Intl.NumberFormat rounds: 1.0005 gives
 * "1.001", where toFixed, which rounds the exact binary value 1.000499…, gives "1.000". Written out
 * here because a page's first Intl.NumberFormat loads the locale's data, 35–60 ms of a cold page
 * load on the bench machine (bench/README).
 */
function fixedDecimal(magnitude: number, digits: number): string {
  const [mantissa = '0', exponent = '0'] = magnitude.toExponential().split('e');
  const significant = mantissa.replace('.', '');
  // How many significant digits the rounded number keeps; at 0 only the rounding of the first one
  // is left (0.0006 → 0.001), below 0 the number rounds to zero.
  const kept = Number(exponent) + 1 + digits;
  let scaled = kept > 0 ? significant.slice(0, kept).padEnd(kept, '0') : '';
  if (kept >= 0 && (significant[kept] ?? '0') >= '5') scaled = roundUp(scaled);
  const text = scaled.padStart(digits + 1, '0');
  return digits === 0 ? text : `${text.slice(0, -digits)}.${text.slice(-digits)}`;
}

/**
 * From here up a magnitude is written in scientific notation, "1,2·10⁶", its mantissa with the
 * decimals asked (at most 6): a long run of digits is hard to read and would widen the page (1e308
 * has 309). Grouped counts stay in full further, up to where their last digits are noise anyway.
 */
const SCIENTIFIC_FROM = 1e6;
const SCIENTIFIC_GROUPED_FROM = 1e15;

/**
 * A number with `digits` decimals in the language's notation, a hyphen-minus for negatives and, when
 * asked, groups of thousands: pt-BR "1.234,5", English "1,234.5"; large magnitudes in scientific
 * notation (SCIENTIFIC_FROM). NaN and ±∞ are "—", and −0 is "0" (Intl writes "-0").
 */
export function formatFixed(
  value: number,
  digits: number,
  language: Language,
  grouping = false,
): string {
  if (!Number.isFinite(value)) return '—';
  const [mark, group] = language === 'en' ? ['.', ','] : [',', '.'];
  if (Math.abs(value) >= (grouping ? SCIENTIFIC_GROUPED_FROM : SCIENTIFIC_FROM)) {
    const [mantissa = '0', exponent = '0'] = value.toExponential(Math.min(digits, 6)).split('e');
    return `${mantissa.replace('.', mark)}·10${superscript(Number(exponent))}`;
  }
  const [whole = '0', fraction] = fixedDecimal(Math.abs(value), digits).split('.');
  const integer = grouping ? whole.replace(/\B(?=(\d{3})+$)/g, group) : whole;
  return `${value < 0 ? '-' : ''}${integer}${fraction === undefined ? '' : mark + fraction}`;
}

/** A count grouped in the reader's notation: 100.000 (pt-BR), 100,000 (English). */
export function formatCount(value: number, language: Language = getLanguage()): string {
  return formatFixed(Math.round(value), 0, language, true);
}

/** A number with a fixed count of decimals (and, when asked, groups of thousands), never "−0". */
export function formatNumber(
  value: number,
  digits = 3,
  language: Language = getLanguage(),
  grouping = false,
): string {
  const text = formatFixed(value, digits, language, grouping);
  // Rounding can leave "-0,000"; show it as 0.
  return /^-0([.,]0+)?$/.test(text) ? text.slice(1) : text.replace('-', '−');
}

const SUPERSCRIPT_DIGITS = '⁰¹²³⁴⁵⁶⁷⁸⁹';

/** An integer in superscript digits: −5 → "⁻⁵". */
export function superscript(exponent: number): string {
  return String(exponent)
    .replace('-', '⁻')
    .replace(/\d/g, (d) => SUPERSCRIPT_DIGITS[Number(d)] as string);
}

/** A number of any size in scientific notation: "3,5·10⁻⁴" (pt-BR) or "3.5·10⁻⁴"; 0 is "0". */
export function formatScientific(
  value: number,
  digits = 1,
  language: Language = getLanguage(),
): string {
  if (!Number.isFinite(value)) return '—';
  if (value === 0) return '0';
  const [mantissa, exponent] = value.toExponential(digits).split('e');
  return `${formatNumber(Number(mantissa), digits, language)}·10${superscript(Number(exponent))}`;
}

/** A size that may be tiny (an error, a gap): under 10⁻³ in scientific notation, else 4 decimals. */
export function formatSmall(value: number, language: Language = getLanguage()): string {
  return value < 1e-3 ? formatScientific(value, 1, language) : formatNumber(value, 4, language);
}

export function radiansToUnits(radians: number, units: AngleUnits = getUnits()): number {
  return units === 'deg' ? (radians * 180) / Math.PI : radians;
}

export function unitsToRadians(value: number, units: AngleUnits = getUnits()): number {
  return units === 'deg' ? (value * Math.PI) / 180 : value;
}

/** An angle in the chosen units, with its symbol: "45,0°" or "0,785 rad". */
export function formatAngle(
  radians: number,
  units: AngleUnits = getUnits(),
  language?: Language,
): string {
  return units === 'deg'
    ? `${formatNumber(radiansToUnits(radians, 'deg'), 1, language)}°`
    : `${formatNumber(radians, 3, language)} rad`;
}

/**
 * Reads a typed number in either notation ("0,5" or "0.5", "−1" with a true minus too), in exponent
 * notation ("1e-3") or as the site writes large and small numbers ("1,2·10⁶", "3.5×10^-4"). NaN when
 * the text is not a number; ±Infinity when it is one too large for a double (1e400, 5000 digits).
 */
export function parseTypedNumber(text: string): number {
  let cleaned = text
    .trim()
    .replace(/\u2212/g, '-')
    .replace(',', '.');
  // "a·10ⁿ" → "aen": the exponent in superscript digits or after a caret.
  const power = /^(.*?)\s*[·×*]\s*10(?:\^\s*([-+]?\d+)|([⁻⁺]?[⁰¹²³⁴⁵⁶⁷⁸⁹]+))$/.exec(cleaned);
  if (power) {
    const exponent =
      power[2] ??
      Array.from(power[3] ?? '', (c) =>
        c === '⁻' ? '-' : c === '⁺' ? '+' : String(SUPERSCRIPT_DIGITS.indexOf(c)),
      ).join('');
    cleaned = `${power[1]}e${exponent}`;
  }
  if (!/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(cleaned)) return NaN;
  return Number(cleaned);
}

/**
 * The largest angle a field takes, 1000 turns either way: beyond it a typed angle is refused as too
 * large (1e308° would overflow to ∞ on the way to radians, and long before that the sine of a huge
 * angle is rounding noise).
 */
export const ANGLE_LIMIT_RADIANS = 2000 * Math.PI;

const PI_MULTIPLE =
  /^([-+])?\s*(?:(\d+(?:\.\d*)?|\.\d+)\s*[*·×]?\s*)?(?:π|pi)\s*(?:[*·×]\s*(\d+(?:\.\d*)?|\.\d+)\s*)?(?:\/\s*(\d+(?:\.\d*)?|\.\d+))?$/i;

/**
 * Reads a typed angle in `units`, giving radians: a number (in those units), or a simple product or
 * quotient of π, which is radians whatever the units: "π", "pi", "π/2", "3π/4", "-pi/6", "2*pi",
 * "0,5π". NaN when the text is no angle; ±Infinity when it is beyond ANGLE_LIMIT_RADIANS.
 */
export function parseTypedAngle(text: string, units: AngleUnits = getUnits()): number {
  const cleaned = text
    .trim()
    .replace(/\u2212/g, '-')
    .replace(/(\d),(\d)/g, '$1.$2');
  const multiple = PI_MULTIPLE.exec(cleaned);
  let radians: number;
  if (multiple) {
    const [, sign, before = '1', after = '1', divisor = '1'] = multiple;
    if (Number(divisor) === 0) return NaN;
    radians =
      ((sign === '-' ? -1 : 1) * Number(before) * Number(after) * Math.PI) / Number(divisor);
  } else {
    const typed = parseTypedNumber(text);
    if (Number.isNaN(typed)) return NaN;
    // Compared in the typed units: 1e308° would overflow to ∞ on the way to radians.
    if (Math.abs(typed) > radiansToUnits(ANGLE_LIMIT_RADIANS, units) * (1 + 1e-12))
      return typed < 0 ? -Infinity : Infinity;
    radians = unitsToRadians(typed, units);
  }
  // With an ulp to spare, so that 360000° itself (2000π by way of degrees) is in.
  if (Math.abs(radians) > ANGLE_LIMIT_RADIANS * (1 + 1e-12))
    return radians < 0 ? -Infinity : Infinity;
  return radians + 0;
}

/** Components in parentheses, separated so the decimal mark is not confused: "(0,5; 1)" or "(0.5, 1)". */
export function formatTuple(
  values: ArrayLike<number>,
  digits = 3,
  language: Language = getLanguage(),
): string {
  const parts = Array.from(values, (v) => formatNumber(v, digits, language));
  return `(${parts.join(language === 'pt' ? '; ' : ', ')})`;
}

/**
 * A quaternion stored [x, y, z, w] written as the lecture does, scalar first: ⟨q0, (q1, q2, q3)⟩.
 */
export function formatQuaternionPair(
  q: ArrayLike<number>,
  digits = 3,
  language: Language = getLanguage(),
): string {
  const vector = formatTuple([q[0] as number, q[1] as number, q[2] as number], digits, language);
  const separator = language === 'pt' ? '; ' : ', ';
  return `⟨${formatNumber(q[3] as number, digits, language)}${separator}${vector}⟩`;
}
