/**
 * Numbers as the reader sees them: in their language's notation (pt-BR writes 0,5; English 0.5),
 * angles in their chosen units. Typing accepts either decimal mark.
 */
import type { AngleUnits, Language } from './preferences';
import { getLanguage, getUnits } from './preferences';

const formatters = new Map<string, Intl.NumberFormat>();

function formatter(language: Language, digits: number): Intl.NumberFormat {
  const key = `${language}:${digits}`;
  let f = formatters.get(key);
  if (!f) {
    f = new Intl.NumberFormat(language === 'en' ? 'en-US' : 'pt-BR', {
      minimumFractionDigits: digits,
      maximumFractionDigits: digits,
      useGrouping: false,
    });
    formatters.set(key, f);
  }
  return f;
}

/** A number with a fixed count of decimals, never "−0". */
export function formatNumber(
  value: number,
  digits = 3,
  language: Language = getLanguage(),
): string {
  if (!Number.isFinite(value)) return '—';
  const text = formatter(language, digits).format(value === 0 ? 0 : value);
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

/** Reads a typed number in either notation ("0,5" or "0.5", "−1" with a true minus too). */
export function parseTypedNumber(text: string): number {
  const cleaned = text
    .trim()
    .replace(/\u2212/g, '-')
    .replace(',', '.');
  if (!/^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/.test(cleaned)) return NaN;
  return Number(cleaned);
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
export function formatQuaternion(
  q: ArrayLike<number>,
  digits = 3,
  language: Language = getLanguage(),
): string {
  const vector = formatTuple([q[0] as number, q[1] as number, q[2] as number], digits, language);
  const separator = language === 'pt' ? '; ' : ', ';
  return `⟨${formatNumber(q[3] as number, digits, language)}${separator}${vector}⟩`;
}
