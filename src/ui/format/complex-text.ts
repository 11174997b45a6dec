/**
 * Complex numbers as the reader sees them: a + bi with the language's decimal mark and a true
 * minus; and the rounding the complex-plane demos apply to what a drag, a key or a field gives.
 */
import type { Language } from '../shell/preferences';
import { formatNumber } from './format';

export type Complex = readonly [number, number];

/** "1,50 + 0,50i", "0,25 − 1,75i": both parts always shown, the sign between them. */
export function formatComplex(z: Complex, digits = 2, language?: Language): string {
  const re = formatNumber(z[0], digits, language);
  const im = formatNumber(Math.abs(z[1]), digits, language);
  // The sign of what is shown (−0,001 shown as 0,00 gets a plus).
  const negative = z[1] < 0 && /[1-9]/.test(im);
  return `${re} ${negative ? '−' : '+'} ${im}i`;
}

/** z with both parts rounded to multiples of `step` (−0 made 0). */
export function snapComplex(z: Complex, step: number): [number, number] {
  const snap = (x: number) => Math.round(x / step) * step + 0;
  // Dividing by the inverse step keeps decimal steps exact (0.01 · 123 is not 1.23).
  const inverse = 1 / step;
  if (Number.isInteger(inverse))
    return [Math.round(z[0] * inverse) / inverse + 0, Math.round(z[1] * inverse) / inverse + 0];
  return [snap(z[0]), snap(z[1])];
}
