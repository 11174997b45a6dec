/**
 * Quaternions as text, the lecture's way: scalar first, q0 + q1 i + q2 j + q3 k, in the reader's
 * number notation (pt-BR writes 0,5).
 */
import type { ReadonlyQuat } from 'gl-matrix';
import { formatNumber } from './format';
import { getLanguage, type Language } from '../shell/preferences';

/** "0,500 + 1,000i − 2,000j + 0,250k" for q = [x, y, z, w] = [1, −2, 0.25, 0.5]. */
export function formatQuaternion(
  q: ReadonlyQuat,
  digits = 3,
  language: Language = getLanguage(),
): string {
  const scalar = formatNumber(q[3], digits, language);
  const terms = (['i', 'j', 'k'] as const).map((unit, i) => {
    const text = formatNumber(q[i] as number, digits, language);
    return text.startsWith('−') ? ` − ${text.slice(1)}${unit}` : ` + ${text}${unit}`;
  });
  return scalar + terms.join('');
}

/**
 * "(1,000; −2,000; 0,250)" in Portuguese (the comma is the decimal mark), "(1.000, −2.000, 0.250)"
 * in English: a 3-vector.
 */
export function formatVector(
  v: ArrayLike<number>,
  digits = 3,
  language: Language = getLanguage(),
): string {
  const parts = [0, 1, 2].map((i) => formatNumber(v[i] as number, digits, language));
  return `(${parts.join(language === 'en' ? ', ' : '; ')})`;
}
