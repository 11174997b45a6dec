/**
 * A sequence of elementary rotations in the address: the turns in the order they are applied, each
 * an axis letter and an angle in degrees, comma-separated: `?A=x180,y180` is Rx(180°) first, then
 * Ry(180°). `I` (or nothing) is the empty sequence, the identity. Pure: no DOM.
 */
import type { AxisIndex } from '../../math/euler';
import type { ElementaryRotation } from '../../math/sequence';
import type { Bilingual } from '../shell/bilingual';
import type { Field } from './url-state';

const DEG = 180 / Math.PI;
const RAD = Math.PI / 180;
const STEP = /^([xyz])\s*([+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:e[+-]?\d+)?)$/i;

export type Sequence = readonly ElementaryRotation[];

const NO_TURN: ElementaryRotation = { axis: 0, angleInRadians: 0 };

/** Degrees with at most 4 decimals, no trailing zeros, no `-0` (the URL's angle form). */
function degreesText(radians: number): string {
  let text = (radians * DEG).toFixed(4);
  if (text.includes('.')) text = text.replace(/\.?0+$/, '');
  return text === '-0' ? '0' : text;
}

/** The URL form of a sequence: `x90,y-45`, or `I` for no turns. */
export function encodeSequence(steps: Sequence): string {
  if (steps.length === 0) return 'I';
  return steps.map((s) => `${'xyz'[s.axis]}${degreesText(s.angleInRadians)}`).join(',');
}

export type SequenceRead =
  | { readonly ok: true; readonly steps: Sequence; readonly clamped: boolean }
  | { readonly ok: false; readonly message: Bilingual };

/** Reads the URL form (case-insensitive, spaces allowed around items); never throws. */
export function decodeSequence(raw: string, maxSteps: number, maxDegrees: number): SequenceRead {
  const text = raw.trim();
  if (text === '' || text.toUpperCase() === 'I') return { ok: true, steps: [], clamped: false };
  const items = text.split(',').map((item) => item.trim());
  if (items.length > maxSteps)
    return {
      ok: false,
      message: {
        pt: `no máximo ${maxSteps} giros`,
        en: `at most ${maxSteps} turns`,
      },
    };
  const steps: ElementaryRotation[] = [];
  let clamped = false;
  for (const item of items) {
    const match = STEP.exec(item);
    const degrees = match ? Number(match[2]) : NaN;
    if (!match || !Number.isFinite(degrees))
      return {
        ok: false,
        message: {
          pt: `"${item.slice(0, 20)}" não é um eixo (x, y ou z) seguido de um ângulo em graus`,
          en: `"${item.slice(0, 20)}" is not an axis (x, y or z) followed by an angle in degrees`,
        },
      };
    const limited = Math.min(maxDegrees, Math.max(-maxDegrees, degrees));
    if (limited !== degrees) clamped = true;
    const axis = (match[1] as string).toLowerCase().charCodeAt(0) - 120;
    steps.push({ axis: axis as AxisIndex, angleInRadians: (limited + 0) * RAD });
  }
  return { ok: true, steps, clamped };
}

function isSequence(value: unknown, maxSteps: number): value is Sequence {
  return (
    Array.isArray(value) &&
    value.length <= maxSteps &&
    value.every(
      (s: Partial<ElementaryRotation>) =>
        (s.axis === 0 || s.axis === 1 || s.axis === 2) && Number.isFinite(s.angleInRadians),
    )
  );
}

/**
 * A URL field holding a sequence of up to `maxSteps` turns, angles clamped to ±`maxDegrees`
 * (with a 'clamped' notice). With `fill`, a shorter sequence is read as that many turns, the
 * missing ones 0° about x (as an editor whose rows cannot be empty shows it).
 */
export function rotationSequence(options: {
  default: Sequence;
  maxSteps: number;
  maxDegrees: number;
  fill?: number;
}): Field<Sequence> {
  const { maxSteps, maxDegrees, fill = 0 } = options;
  const filled = (steps: Sequence): Sequence =>
    steps.length >= fill
      ? steps
      : [...steps, ...Array.from({ length: fill - steps.length }, () => NO_TURN)];
  if (!isSequence(options.default, maxSteps))
    throw new RangeError('rotationSequence: the default is not a valid sequence.');
  const fallback = options.default;
  const fallbackText = encodeSequence(fallback);
  return {
    type: 'sequence',
    default: fallback,
    decode(raw, key) {
      const read = decodeSequence(raw, maxSteps, maxDegrees);
      if (!read.ok)
        return {
          ok: false,
          message: {
            pt: `O valor do parâmetro "${key}" não é válido (${read.message.pt}); esperava giros como x90,y-45 (até ${maxSteps}). Usei o valor padrão (${fallbackText}).`,
            en: `The value of parameter "${key}" is not valid (${read.message.en}); expected turns such as x90,y-45 (up to ${maxSteps}). Using the default (${fallbackText}).`,
          },
        };
      if (!read.clamped) return { ok: true, value: filled(read.steps) };
      return {
        ok: true,
        value: filled(read.steps),
        kind: 'clamped',
        message: {
          pt: `Os ângulos do parâmetro "${key}" passam de ±${maxDegrees}° e foram ajustados (${encodeSequence(read.steps)}).`,
          en: `The angles of parameter "${key}" go beyond ±${maxDegrees}° and were clamped (${encodeSequence(read.steps)}).`,
        },
      };
    },
    encode(value) {
      return encodeSequence(isSequence(value, maxSteps) ? value : fallback);
    },
  };
}
