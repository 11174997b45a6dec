/**
 * Interpolating orientations: lerp, nlerp and slerp between two keys, SQUAD (Shoemake 1987) and a
 * spline through many keys, and angular velocity by central differences for the plots.
 *
 * `path` chooses between the two arcs that join two orientations on S³: 'shortest' negates the second
 * key when the dot product is negative (the rotation that turns least); 'direct' never negates, so
 * the long arc the lecture shows can be followed.
 */
import type { quat, ReadonlyQuat, vec3 } from 'gl-matrix';
import { length4 } from './internal';
import { conjugate, dot4, hamilton, normalizeQuat, quatExp, quatLog } from './quat';

export type InterpolationPath = 'shortest' | 'direct';

const scratchA: quat = new Float64Array(4);
const scratchB: quat = new Float64Array(4);
const scratchC: quat = new Float64Array(4);
const scratchD: quat = new Float64Array(4);

/** Raw component-wise lerp (1 − t) a + t b, not normalized: the lesson shows its length shrink. */
export function lerp4(out: quat, a: ReadonlyQuat, b: ReadonlyQuat, t: number): quat {
  const ax = a[0],
    ay = a[1],
    az = a[2],
    aw = a[3];
  out[0] = ax + t * (b[0] - ax);
  out[1] = ay + t * (b[1] - ay);
  out[2] = az + t * (b[2] - az);
  out[3] = aw + t * (b[3] - aw);
  return out;
}

/**
 * Normalized lerp: lerp4 then normalize. Same path as slerp, but not at constant speed. When the
 * lerp passes through 0 (opposite keys on the direct path, at t = ½) the result is the identity.
 */
export function nlerp(
  out: quat,
  a: ReadonlyQuat,
  b: ReadonlyQuat,
  t: number,
  path: InterpolationPath = 'shortest',
): quat {
  const sign = path === 'shortest' && dot4(a, b) < 0 ? -1 : 1;
  const ax = a[0],
    ay = a[1],
    az = a[2],
    aw = a[3];
  out[0] = ax + t * (sign * b[0] - ax);
  out[1] = ay + t * (sign * b[1] - ay);
  out[2] = az + t * (sign * b[2] - az);
  out[3] = aw + t * (sign * b[3] - aw);
  return normalizeQuat(out, out);
}

/**
 * Spherical linear interpolation (Shoemake 1985; lecture, "Slerp"):
 *   slerp(a, b, t) = sin((1 − t)Ω)/sin Ω · a + sin(tΩ)/sin Ω · b,  cos Ω = a·b,
 * along the great arc of S³ at constant angular speed. Expects unit keys. Very close keys use nlerp
 * (the same to rounding); nearly opposite keys walk from a along the perpendicular direction of
 * their plane, and exactly opposite ones (Ω = π, every great circle joins them) through a fixed
 * perpendicular quaternion, so the result is always unit, never NaN.
 */
export function slerp(
  out: quat,
  a: ReadonlyQuat,
  b: ReadonlyQuat,
  t: number,
  path: InterpolationPath = 'shortest',
): quat {
  // Kept short on purpose: under V8's inlining limit, so a caller's loop pays no call (or boxing).
  const ax = a[0],
    ay = a[1],
    az = a[2],
    aw = a[3];
  const bx = b[0],
    by = b[1],
    bz = b[2],
    bw = b[3];
  const dot = ax * bx + ay * by + az * bz + aw * bw;
  const sign = dot < 0 && path === 'shortest' ? -1 : 1;
  const cosine = sign * dot;
  // acos loses digits near 0 and π, but near 0 the weights do not care (they tend to 1 − t and t)
  // and near π the branch for opposite keys takes over.
  const omega = Math.acos(cosine > 1 ? 1 : cosine < -1 ? -1 : cosine);
  // Very close keys: nlerp is the same to rounding, and exactly unit. Nearly opposite: see there.
  if (!(omega > 1e-6)) return nlerp(out, a, b, t, path);
  if (Math.PI - omega < 1e-3) return slerpNearlyOpposite(out, a, b, t, path);
  const sine = Math.sin(omega);
  const wa = Math.sin((1 - t) * omega) / sine;
  const wb = (sign * Math.sin(t * omega)) / sine;
  out[0] = wa * ax + wb * bx;
  out[1] = wa * ay + wb * by;
  out[2] = wa * az + wb * bz;
  out[3] = wa * aw + wb * bw;
  return out;
}

/** slerp's branch for nearly opposite keys (Ω near π), apart so the common path stays small. */
function slerpNearlyOpposite(
  out: quat,
  a: ReadonlyQuat,
  b: ReadonlyQuat,
  t: number,
  path: InterpolationPath,
): quat {
  const ax = a[0],
    ay = a[1],
    az = a[2],
    aw = a[3];
  const cosine = dot4(a, b);
  const sign = path === 'shortest' && cosine < 0 ? -1 : 1;
  const bx = sign * b[0],
    by = sign * b[1],
    bz = sign * b[2],
    bw = sign * b[3];
  const c0 = sign * cosine;
  // Here acos(a·b) has lost digits; 2 atan2(|a − b|, |a + b|) has not.
  const omega =
    2 *
    Math.atan2(
      length4(ax - bx, ay - by, az - bz, aw - bw),
      length4(ax + bx, ay + by, az + bz, aw + bw),
    );
  // Nearly opposite keys: the weights above would be huge and cancel. Walk instead from a along
  // the unit p ⟂ a in the plane of a and b: out = cos(tΩ) a + sin(tΩ) p. Gram–Schmidt twice keeps
  // p exactly perpendicular to a however small b + a is. When b = −a exactly every great circle
  // joins them, and p = a·(−k) is taken.
  let px = bx - c0 * ax,
    py = by - c0 * ay,
    pz = bz - c0 * az,
    pw = bw - c0 * aw;
  const along = px * ax + py * ay + pz * az + pw * aw;
  px -= along * ax;
  py -= along * ay;
  pz -= along * az;
  pw -= along * aw;
  let length = length4(px, py, pz, pw);
  if (!(length > 1e-150)) {
    px = -ay;
    py = ax;
    pz = -aw;
    pw = az;
    length = length4(px, py, pz, pw);
  }
  const c = Math.cos(t * omega),
    s = Math.sin(t * omega) / length;
  out[0] = c * ax + s * px;
  out[1] = c * ay + s * py;
  out[2] = c * az + s * pz;
  out[3] = c * aw + s * pw;
  return normalizeQuat(out, out);
}

/**
 * The SQUAD control point of key q between its neighbours (Shoemake 1987; Dam, Koch and Lillholm,
 * DIKU-TR-98/5, eq. 6.16):
 *   s = q · exp(−(log(q⁻¹ qNext) + log(q⁻¹ qPrev)) / 4).
 * Neighbours are taken on q's side of S³ (negated when their dot with q is negative). Unit keys.
 */
export function squadControlPoint(
  out: quat,
  qPrev: ReadonlyQuat,
  q: ReadonlyQuat,
  qNext: ReadonlyQuat,
): quat {
  return controlPoint(out, qPrev, q, qNext, 1, 1, 1);
}

/**
 * SQUAD between keys q0 and q1 with control points s0 and s1:
 *   squad(t) = slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2t(1 − t)),
 * all slerps on the direct path, so the keys must already be on one side of S³ (as
 * `createQuatSpline` arranges).
 */
export function squad(
  out: quat,
  q0: ReadonlyQuat,
  s0: ReadonlyQuat,
  s1: ReadonlyQuat,
  q1: ReadonlyQuat,
  t: number,
): quat {
  slerp(scratchC, q0, q1, t, 'direct');
  slerp(scratchD, s0, s1, t, 'direct');
  return slerp(out, scratchC, scratchD, 2 * t * (1 - t), 'direct');
}

/**
 * Control point of key q for the segment that leaves it (outgoing) or arrives at it, for segments of
 * durations hPrev (before q) and hNext (after q). It sets the body angular velocity at q to the
 * finite difference W = (log(q⁻¹ qNext) − log(q⁻¹ qPrev)) / (hPrev + hNext), which both segments
 * then share, so |ω| is continuous at q for any key times. With equal durations it is Shoemake's
 * control point, whichever segment it serves.
 */
function controlPoint(
  out: quat,
  qPrev: ReadonlyQuat,
  q: ReadonlyQuat,
  qNext: ReadonlyQuat,
  hPrev: number,
  hNext: number,
  segment: 1 | -1,
): quat {
  conjugate(scratchA, q);
  alignedProduct(scratchB, scratchA, qNext, q);
  quatLog(scratchB, scratchB); // log(q⁻¹ qNext)
  alignedProduct(scratchC, scratchA, qPrev, q);
  quatLog(scratchC, scratchC); // log(q⁻¹ qPrev)
  const total = hPrev + hNext;
  for (let i = 0; i < 3; i++) {
    const next = scratchB[i] as number;
    const prev = scratchC[i] as number;
    const velocity = (next - prev) / total;
    // Outgoing: V = log(q⁻¹ qNext) + 2 log(q⁻¹ s) = W hNext. Incoming: V = −log(q⁻¹ qPrev) − 2 log(q⁻¹ s) = W hPrev.
    scratchD[i] = segment === 1 ? (velocity * hNext - next) / 2 : -(velocity * hPrev + prev) / 2;
  }
  scratchD[3] = 0;
  quatExp(scratchD, scratchD);
  return hamilton(out, q, scratchD);
}

/** out = conj(q) · other, with other negated first if it lies on the far side of S³ from q. */
function alignedProduct(
  out: quat,
  qConjugate: ReadonlyQuat,
  other: ReadonlyQuat,
  q: ReadonlyQuat,
): quat {
  const sign = dot4(q, other) < 0 ? -1 : 1;
  out[0] = sign * other[0];
  out[1] = sign * other[1];
  out[2] = sign * other[2];
  out[3] = sign * other[3];
  return hamilton(out, qConjugate, out);
}

/** How a spline goes from key to key. */
export type SplineKind = 'slerp' | 'squad';

/** Keys, their times and the control points of a spline through them; made by `createQuatSpline`. */
export interface QuatSpline {
  /** Unit keys, each on the same side of S³ as the one before it. */
  readonly keys: readonly ReadonlyQuat[];
  /** Strictly increasing key times. */
  readonly times: readonly number[];
  /** Per segment i (from key i to key i + 1): its start and end control points. */
  readonly controls: readonly (readonly [ReadonlyQuat, ReadonlyQuat])[];
}

/**
 * Prepares a spline through n ≥ 2 keys at the given times (default 0, 1, …, n − 1): normalizes the
 * keys, puts each on the side of S³ of the previous one (so every segment takes the short arc), and
 * computes SQUAD control points that give every inner key one angular velocity from both sides. End
 * keys are their own control points. Allocates once; sampling does not.
 * @throws RangeError for fewer than 2 keys or times that are not finite and strictly increasing.
 */
export function createQuatSpline(
  keys: readonly ReadonlyQuat[],
  times?: readonly number[],
): QuatSpline {
  const n = keys.length;
  if (n < 2) throw new RangeError('A spline needs at least 2 keys.');
  const keyTimes = times ? [...times] : keys.map((_, i) => i);
  if (keyTimes.length !== n)
    throw new RangeError(`Expected ${n} key times, got ${keyTimes.length}.`);
  for (let i = 0; i < n; i++) {
    const time = keyTimes[i] as number;
    if (!Number.isFinite(time)) throw new RangeError(`Key time ${i} is not a finite number.`);
    if (i > 0 && !(time > (keyTimes[i - 1] as number))) {
      throw new RangeError('Key times must be strictly increasing.');
    }
  }
  const aligned: quat[] = [];
  for (let i = 0; i < n; i++) {
    const key = normalizeQuat(new Float64Array(4), keys[i] as ReadonlyQuat);
    const previous = aligned[i - 1];
    if (previous && dot4(previous, key) < 0)
      for (let c = 0; c < 4; c++) key[c] = -(key[c] as number);
    aligned.push(key);
  }
  // The control point of key i for the segment leaving it (1) or arriving at it (−1).
  const control = (i: number, segment: 1 | -1): quat => {
    const key = aligned[i] as quat;
    if (i === 0 || i === n - 1) return Float64Array.from(key);
    const hPrev = (keyTimes[i] as number) - (keyTimes[i - 1] as number);
    const hNext = (keyTimes[i + 1] as number) - (keyTimes[i] as number);
    const previous = aligned[i - 1] as quat;
    const next = aligned[i + 1] as quat;
    return controlPoint(new Float64Array(4), previous, key, next, hPrev, hNext, segment);
  };
  const controls: (readonly [quat, quat])[] = [];
  for (let i = 0; i < n - 1; i++) controls.push([control(i, 1), control(i + 1, -1)]);
  return { keys: aligned, times: keyTimes, controls };
}

/**
 * The spline's orientation at a time (clamped to the first and last key times): piecewise slerp
 * ('slerp', continuous but with jumps in angular velocity at the keys) or SQUAD ('squad', smooth).
 */
export function sampleQuatSpline(
  out: quat,
  spline: QuatSpline,
  time: number,
  kind: SplineKind = 'squad',
): quat {
  const { keys, times, controls } = spline;
  const last = times.length - 1;
  if (!(time > (times[0] as number))) return copy4(out, keys[0] as ReadonlyQuat);
  if (!(time < (times[last] as number))) return copy4(out, keys[last] as ReadonlyQuat);
  // Binary search for the segment [times[i], times[i + 1]) holding the time.
  let low = 0,
    high = last;
  while (high - low > 1) {
    const mid = (low + high) >> 1;
    if ((times[mid] as number) <= time) low = mid;
    else high = mid;
  }
  const t0 = times[low] as number;
  const t = (time - t0) / ((times[low + 1] as number) - t0);
  const q0 = keys[low] as ReadonlyQuat;
  const q1 = keys[low + 1] as ReadonlyQuat;
  if (kind === 'slerp') return slerp(out, q0, q1, t, 'direct');
  const [s0, s1] = controls[low] as readonly [ReadonlyQuat, ReadonlyQuat];
  return squad(out, q0, s0, s1, q1, t);
}

function copy4(out: quat, q: ReadonlyQuat): quat {
  out[0] = q[0];
  out[1] = q[1];
  out[2] = q[2];
  out[3] = q[3];
  return out;
}

/** A function of time that writes an orientation, such as a bound `sampleQuatSpline`. */
export type QuatSampler = (out: quat, time: number) => quat;

const before: quat = new Float64Array(4);
const after: quat = new Float64Array(4);

/**
 * The angular velocity ω (radians per unit of time, world frame) of an animated orientation at a
 * time, by the central difference ω ≈ 2 log(q(t + h) q(t − h)⁻¹) / (2h), which equals dq/dt = ½ ω q
 * to O(h²). The sign of q does not matter: the log is taken on the short arc.
 */
export function angularVelocity(out: vec3, sample: QuatSampler, time: number, h = 1e-4): vec3 {
  sample(before, time - h);
  sample(after, time + h);
  conjugate(before, before);
  hamilton(after, after, before);
  if (after[3] < 0) for (let i = 0; i < 4; i++) after[i] = -(after[i] as number);
  normalizeQuat(after, after);
  quatLog(after, after);
  const scale = 2 / (2 * h);
  out[0] = scale * (after[0] as number);
  out[1] = scale * (after[1] as number);
  out[2] = scale * (after[2] as number);
  return out;
}
