/**
 * The keys of the slide "Interpolando mais que duas rotações" and what is measured on them, apart
 * from the page so they can be tested: the URL form of a list of timed keys, the edits the student
 * makes (add, remove, reorder, retime) as pure functions, and the angular speed on either side of
 * each inner key, where piecewise slerp jumps and SQUAD does not.
 */
import type { quat } from 'gl-matrix';
import {
  angularVelocity,
  createQuatSpline,
  sampleQuatSpline,
  type QuatSpline,
  type SplineKind,
} from '../../math/interpolate';
import { quatFromEuler } from '../../math/euler';
import type { Bilingual } from '../../ui/shell/strings';
import {
  list,
  number,
  quaternion,
  settle,
  type Decoded,
  type Field,
  type QuatTuple,
} from '../../ui/demo/url-state';

/** One key: its time in seconds and its orientation (unit, [x, y, z, w]). */
export interface Key {
  readonly time: number;
  readonly q: QuatTuple;
}

export const MIN_KEYS = 3;
export const MAX_KEYS = 6;
/** Key times lie in [0, MAX_TIME] seconds, written with 2 decimals. */
export const MAX_TIME = 20;
/** The least time between neighbouring keys. */
export const MIN_GAP = 0.1;

const timeField = number({ min: 0, max: MAX_TIME, default: 0, step: 0.01 });
// 6 decimals keep a key to about 1e-6: far below what the plots or readouts show.
const quatField = quaternion({ default: [0, 0, 0, 1] });

/** A key in the URL: `time,x,y,z,w`. */
export const keyField: Field<Key> = {
  type: 'quaternion',
  default: { time: 0, q: [0, 0, 0, 1] },
  decode(raw, key): Decoded<Key> {
    const comma = raw.indexOf(',');
    const expected: Bilingual = {
      pt: 'um tempo e um quatérnio: t,x,y,z,w',
      en: 'a time and a quaternion: t,x,y,z,w',
    };
    if (comma < 0) return { ok: false, message: refused(raw, key, expected) };
    const time = timeField.decode(raw.slice(0, comma), key);
    const q = quatField.decode(raw.slice(comma + 1), key);
    if (!time.ok) return time;
    if (!q.ok) return q;
    const value = { time: time.value, q: q.value };
    if ('kind' in time) return { ...time, value };
    if ('kind' in q) return { ...q, value };
    return { ok: true, value };
  },
  encode(value) {
    const ok = typeof value === 'object' && value !== null && 'time' in value && 'q' in value;
    return ok
      ? `${timeField.encode(value.time)},${quatField.encode(value.q)}`
      : `${timeField.encode(0)},${quatField.encode([0, 0, 0, 1])}`;
  },
};

function refused(raw: string, key: string, expected: Bilingual): Bilingual {
  return {
    pt: `O valor "${raw}" de "${key}" não é ${expected.pt}.`,
    en: `The value "${raw}" of "${key}" is not ${expected.en}.`,
  };
}

/** Why a list of keys cannot be animated (times not increasing by MIN_GAP), or null. */
export function keysProblem(keys: readonly Key[]): Bilingual | null {
  for (let i = 1; i < keys.length; i++) {
    const gap = (keys[i] as Key).time - (keys[i - 1] as Key).time;
    if (!(gap >= MIN_GAP - 1e-9))
      return {
        pt: `Os tempos das chaves precisam crescer, com pelo menos ${String(MIN_GAP).replace('.', ',')} s entre vizinhas (chaves ${i} e ${i + 1}).`,
        en: `Key times must increase, at least ${MIN_GAP} s apart (keys ${i} and ${i + 1}).`,
      };
  }
  return null;
}

const deg = Math.PI / 180;
/** The airplane's yaw, pitch and roll (intrinsic Z-Y-X), in degrees, as [x, y, z, w]. */
const yawPitchRoll = (yaw: number, pitch: number, roll: number): QuatTuple =>
  Array.from(
    quatFromEuler(new Float64Array(4), [yaw * deg, pitch * deg, roll * deg], 'ZYX'),
  ) as unknown as QuatTuple;

/**
 * The starting keys: a short flight whose legs differ in turn and in duration, so piecewise slerp
 * changes speed at every inner key.
 */
export const DEFAULT_KEYS: readonly Key[] = [
  { time: 0, q: yawPitchRoll(0, 0, 0) },
  { time: 1, q: yawPitchRoll(60, -20, 30) },
  { time: 3, q: yawPitchRoll(150, 10, -20) },
  { time: 3.8, q: yawPitchRoll(100, 40, 60) },
  { time: 5, q: yawPitchRoll(20, -10, 0) },
].map((key) => settle(keyField, key));

/** The URL field of the keys. */
export const keysField = list(keyField, {
  default: DEFAULT_KEYS,
  minCount: MIN_KEYS,
  maxCount: MAX_KEYS,
  what: { pt: 't,x,y,z,w (tempo e quatérnio)', en: 't,x,y,z,w (time and quaternion)' },
  rule: keysProblem,
});

/** The spline through the keys, ready to sample. */
export function splineOf(keys: readonly Key[]): QuatSpline {
  return createQuatSpline(
    keys.map((k) => k.q),
    keys.map((k) => k.time),
  );
}

/* ------------------------------------------------------------------------------------------ */
/* Edits: each returns a new list (or the same one when the edit is not possible).             */

/**
 * A key inserted after key `index`, halfway in time to the next one (or MIN_GAP·10 after the last,
 * within MAX_TIME), at the orientation the spline has there, so the animation hardly changes.
 * The same list when there is no room (MAX_KEYS, or too little time).
 */
export function addKey(keys: readonly Key[], index: number, kind: SplineKind): readonly Key[] {
  if (keys.length >= MAX_KEYS) return keys;
  const here = keys[index];
  if (!here) return keys;
  const next = keys[index + 1];
  const time = next ? (here.time + next.time) / 2 : Math.min(MAX_TIME, here.time + 1);
  const rounded = Math.round(time * 100) / 100;
  if (rounded - here.time < MIN_GAP || (next && next.time - rounded < MIN_GAP)) return keys;
  const q = sampleQuatSpline(new Float64Array(4), splineOf(keys), rounded, kind);
  const added = settle(keyField, { time: rounded, q: Array.from(q) as unknown as QuatTuple });
  return [...keys.slice(0, index + 1), added, ...keys.slice(index + 1)];
}

/** Without key `index`; the same list at MIN_KEYS. */
export function removeKey(keys: readonly Key[], index: number): readonly Key[] {
  if (keys.length <= MIN_KEYS || !keys[index]) return keys;
  return keys.filter((_, i) => i !== index);
}

/**
 * Key `index` swapped with its neighbour (`by` = −1 earlier, +1 later): the orientations change
 * places, the times stay where they are (they must keep increasing).
 */
export function moveKey(keys: readonly Key[], index: number, by: -1 | 1): readonly Key[] {
  const a = keys[index];
  const b = keys[index + by];
  if (!a || !b) return keys;
  return keys.map((key, i) =>
    i === index ? { time: a.time, q: b.q } : i === index + by ? { time: b.time, q: a.q } : key,
  );
}

/** The range key `index`'s time may take: MIN_GAP from its neighbours, within [0, MAX_TIME]. */
export function timeRange(keys: readonly Key[], index: number): { min: number; max: number } {
  const previous = keys[index - 1];
  const next = keys[index + 1];
  return {
    min: previous ? Math.round((previous.time + MIN_GAP) * 100) / 100 : 0,
    max: next ? Math.round((next.time - MIN_GAP) * 100) / 100 : MAX_TIME,
  };
}

/** Key `index` at a new time, or null when the time is outside `timeRange`. */
export function retimeKey(
  keys: readonly Key[],
  index: number,
  time: number,
): readonly Key[] | null {
  const key = keys[index];
  const { min, max } = timeRange(keys, index);
  if (!key || !(time >= min - 1e-9 && time <= max + 1e-9)) return null;
  const settled = settle(keyField, { time, q: key.q });
  return keys.map((k, i) => (i === index ? settled : k));
}

/** Key `index` with a new orientation, rounded as the URL keeps it. */
export function turnKey(keys: readonly Key[], index: number, q: ArrayLike<number>): readonly Key[] {
  const key = keys[index];
  if (!key) return keys;
  const settled = settle(keyField, { time: key.time, q: Array.from(q) as unknown as QuatTuple });
  return keys.map((k, i) => (i === index ? settled : k));
}

/* ------------------------------------------------------------------------------------------ */
/* Angular speed                                                                                */

/** How far from a key the one-sided speeds are read, and the difference step there. */
const SIDE = 2e-5;
const STEP = 1e-5;

/** |ω| of the spline at a time (rad/s), by the math library's central difference. */
export function angularSpeed(spline: QuatSpline, kind: SplineKind, time: number): number {
  const omega = angularVelocity(
    new Float64Array(3),
    (out: quat, at: number) => sampleQuatSpline(out, spline, at, kind),
    time,
    STEP,
  );
  return Math.hypot(omega[0] as number, omega[1] as number, omega[2] as number);
}

/** The angular speed just before and just after an inner key (rad/s). */
export interface Joint {
  readonly index: number;
  readonly time: number;
  readonly before: number;
  readonly after: number;
}

/** At every inner key: |ω| a moment before and a moment after, for one kind of spline. */
export function joints(spline: QuatSpline, kind: SplineKind): Joint[] {
  const out: Joint[] = [];
  for (let i = 1; i < spline.times.length - 1; i++) {
    const time = spline.times[i] as number;
    out.push({
      index: i,
      time,
      before: angularSpeed(spline, kind, time - SIDE),
      after: angularSpeed(spline, kind, time + SIDE),
    });
  }
  return out;
}

/** |ω| at `count` evenly spaced times from the first key to the last (a plot's points). */
export function speedCurve(
  spline: QuatSpline,
  kind: SplineKind,
  count: number,
): { times: number[]; speeds: number[] } {
  const first = spline.times[0] as number;
  const last = spline.times[spline.times.length - 1] as number;
  const times: number[] = [];
  const speeds: number[] = [];
  for (let i = 0; i < count; i++) {
    // Inside the ends: a central difference across the first or last key would see a standstill.
    const time = first + STEP + ((last - first - 2 * STEP) * i) / (count - 1);
    times.push(time);
    speeds.push(angularSpeed(spline, kind, time));
  }
  return { times, speeds };
}
