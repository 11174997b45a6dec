/**
 * The one rule for what a person types into a number or angle field, so every field on the site
 * answers alike: text that is no number, or a number too large to use, is refused with a message at
 * the field saying which, and nothing changes (the other fields keep their values). Angles are read
 * by parseTypedAngle: a number in the reader's units or a multiple of π, up to 1000 turns.
 */
import { ANGLE_LIMIT_RADIANS, formatCount } from '../format/format';
import type { AngleUnits } from '../shell/preferences';
import { getUnits } from '../shell/preferences';
import type { Bilingual } from '../shell/strings';

/** A number a double cannot hold (parseTypedNumber gave ±∞): 5000 digits, 1e400. */
export const NUMBER_TOO_LARGE: Bilingual = {
  pt: 'Número grande demais (passa de 10³⁰⁸).',
  en: 'That number is too large (beyond 10³⁰⁸).',
};

/** What a refused typed number (NaN or ±∞ from parseTypedNumber) gets: `notANumber`, or too large. */
export function numberRefusal(typed: number, notANumber: Bilingual): Bilingual {
  return Number.isNaN(typed) ? notANumber : NUMBER_TOO_LARGE;
}

/**
 * The message for a refused typed angle (NaN: no angle; ±∞: beyond 1000 turns), its example in the
 * units the field is in.
 */
export function angleRefusal(typed: number, units: AngleUnits = getUnits()): Bilingual {
  const degrees = units === 'deg';
  if (Number.isNaN(typed))
    return degrees
      ? {
          pt: 'Digite um ângulo em graus, como 45 ou −12,5.',
          en: 'Type an angle in degrees, such as 45 or −12.5.',
        }
      : {
          pt: 'Digite um ângulo em radianos, como π/2, −π/6 ou 1,2.',
          en: 'Type an angle in radians, such as π/2, −π/6 or 1.2.',
        };
  const limit = (language: 'pt' | 'en') =>
    degrees
      ? `±${formatCount((ANGLE_LIMIT_RADIANS * 180) / Math.PI, language)}°`
      : `±${Math.round(ANGLE_LIMIT_RADIANS / Math.PI)}π rad`; // 2000π: grouped, 2.000π misreads
  return {
    pt: `Ângulo grande demais: use no máximo mil voltas (${limit('pt')}).`,
    en: `That angle is too large: at most a thousand turns (${limit('en')}).`,
  };
}
