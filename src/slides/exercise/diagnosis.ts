/**
 * The exercise's grading, as pure logic: the (q, v) pairs a student's shader is run on, the right
 * answer for each, and the typical mistakes recognised by their output. Pure: no DOM, no WebGL (the
 * GPU side is grader.ts).
 *
 * The right answer for a quaternion that is not unit: the rotation by q/|q|. That is what the
 * sandwich q p q⁻¹ gives for any non-zero q (the scale cancels against the inverse's), so a shader
 * must either normalize q or use the true inverse; the two-cross-product form, and q p q* with the
 * conjugate, need |q| = 1 and otherwise stretch or shear the model.
 */
import type { ReadonlyQuat, ReadonlyVec3 } from 'gl-matrix';
import { normalizeQuat, rotateVec3 } from '../../math/quat';
import { randomUnitQuat, seededRandom } from '../../math/random';

/** [x, y, z, w], the scalar in w, as the shader's u_rotation. */
export type Quat4 = [number, number, number, number];
export type Vec3 = [number, number, number];

export interface GradeCase {
  readonly q: Quat4;
  readonly v: Vec3;
  /** 'random' unit q, 'scaled' (|q| ≠ 1), or a known pose of the WebGL tests. */
  readonly kind: 'random' | 'scaled' | 'pose';
  /** A pose's name, e.g. '90° about Z'. */
  readonly name?: string;
}

/** The known poses of tests/e2e/gl.spec.ts, with the +X marker and where it lands. */
export const KNOWN_POSES: readonly { name: string; q: Quat4; v: Vec3; landsAt: Vec3 }[] = [
  { name: '90° Z', q: [0, 0, Math.SQRT1_2, Math.SQRT1_2], v: [1, 0, 0], landsAt: [0, 1, 0] },
  { name: '180° X', q: [1, 0, 0, 0], v: [1, 0, 0], landsAt: [1, 0, 0] },
  { name: '120° (1,1,1)', q: [0.5, 0.5, 0.5, 0.5], v: [1, 0, 0], landsAt: [0, 1, 0] },
  // The same poses with a vertex they do move (+X stays put under a turn about X).
  { name: '180° X', q: [1, 0, 0, 0], v: [0, 1, 0], landsAt: [0, -1, 0] },
  { name: '120° (1,1,1)', q: [0.5, 0.5, 0.5, 0.5], v: [0, 0, 1], landsAt: [1, 0, 0] },
];

export const RANDOM_CASES = 200;
export const SCALED_CASES = 40;

const f = Math.fround;

/**
 * The cases, the same for every run (seeded): RANDOM_CASES uniform rotations with vertices in
 * [−1.5, 1.5]³, SCALED_CASES with |q| in [0.5, 0.8] ∪ [1.25, 2], and the known poses. Components are
 * rounded to float32, as the GPU receives them, so the expected values are exact for those inputs.
 */
export function gradeCases(seed = 9): GradeCase[] {
  const random = seededRandom(seed);
  const unit = new Float64Array(4);
  const vertex = (): Vec3 => [f(3 * random() - 1.5), f(3 * random() - 1.5), f(3 * random() - 1.5)];
  const cases: GradeCase[] = [];
  for (let i = 0; i < RANDOM_CASES + SCALED_CASES; i++) {
    randomUnitQuat(unit, random);
    const scaled = i >= RANDOM_CASES;
    const pick = random();
    const s = !scaled ? 1 : pick < 0.5 ? 0.5 + 0.6 * pick : 1.25 + 1.5 * (pick - 0.5);
    cases.push({
      q: Array.from(unit, (c) => f(s * c)) as Quat4,
      v: vertex(),
      kind: scaled ? 'scaled' : 'random',
    });
  }
  for (const pose of KNOWN_POSES)
    cases.push({ q: pose.q.map(f) as Quat4, v: pose.v, kind: 'pose', name: pose.name });
  return cases;
}

/** The right answer: v turned by q/|q| (the sandwich q p q⁻¹ for any non-zero q). */
export function expectedRotation(q: ReadonlyQuat, v: ReadonlyVec3): Vec3 {
  const unit = normalizeQuat(new Float64Array(4), q);
  return Array.from(rotateVec3(new Float64Array(3), unit, v)) as Vec3;
}

/** The two-cross-product form with q as it is (not normalized), factor 2 or another. */
function crossForm(q: ReadonlyQuat, v: ReadonlyVec3, factor: number): Vec3 {
  const [ux, uy, uz, w] = q as unknown as Quat4;
  const [vx, vy, vz] = v as unknown as Vec3;
  const tx = factor * (uy * vz - uz * vy),
    ty = factor * (uz * vx - ux * vz),
    tz = factor * (ux * vy - uy * vx);
  return [
    vx + w * tx + (uy * tz - uz * ty),
    vy + w * ty + (uz * tx - ux * tz),
    vz + w * tz + (ux * ty - uy * tx),
  ];
}

/** A typical mistake, by what it does to v. */
export type Mistake =
  | 'inverse'
  | 'no-conjugate'
  | 'scalar-first'
  | 'no-factor-2'
  | 'not-normalized'
  | 'ignores-uniform';

/** What each mistake computes (for a unit q unless said otherwise). */
export const MISTAKES: Readonly<Record<Mistake, (q: Quat4, v: Vec3) => Vec3[]>> = {
  // q⁻¹ p q: the rotation by the conjugate.
  inverse: (q, v) => [expectedRotation([-q[0], -q[1], -q[2], q[3]], v)],
  // q p q, the conjugate forgotten (or on both sides, q* p q*: the same). With q = (u, w) and
  // p = (v, 0), q p = (w v + u × v, −u·v), and times q again the vector part is
  // (w² + |u|²) v − 2 (u·v) u, using (u × v) × u = |u|² v − (u·v) u; the scalar is −2w (u·v).
  // For q unit, u = sin(θ/2) n: v − (1 − cos θ)(n·v) n, v's part along n times cos θ and the rest
  // kept — a scaling along the axis (a reflection past 90°), not a rotation.
  'no-conjugate': (q, v) => {
    const length2 = q[0] ** 2 + q[1] ** 2 + q[2] ** 2 + q[3] ** 2;
    const along = 2 * (q[0] * v[0] + q[1] * v[1] + q[2] * v[2]);
    return [[0, 1, 2].map((i) => length2 * (v[i] as number) - along * (q[i] as number)) as Vec3];
  },
  // q.x read as the scalar and q.yzw as the vector part.
  'scalar-first': (q, v) => [
    expectedRotation([q[1], q[2], q[3], q[0]], v),
    crossForm([q[1], q[2], q[3], q[0]], v, 2),
  ],
  // t = u × v instead of 2 (u × v); and the same slip in the sandwich-derived
  // v + 2w(u × v) + 2u × (u × v) written without both 2s.
  'no-factor-2': (q, v) => [crossForm(q, v, 1)],
  // For |q| ≠ 1: the cross form with q as it is, or q p q* (= |q|² times the rotation).
  'not-normalized': (q, v) => {
    const length2 = q[0] ** 2 + q[1] ** 2 + q[2] ** 2 + q[3] ** 2;
    const turned = expectedRotation(q, v);
    return [crossForm(q, v, 2), turned.map((c) => c * length2) as Vec3];
  },
  'ignores-uniform': (_q, v) => [[v[0], v[1], v[2]]],
};

/** How far the captured gl_Position is from (p, 1); Infinity when it is not finite. */
export function positionError(got: readonly number[], p: Readonly<Vec3>): number {
  const d = Math.hypot(
    (got[0] ?? NaN) - p[0],
    (got[1] ?? NaN) - p[1],
    (got[2] ?? NaN) - p[2],
    (got[3] ?? NaN) - 1,
  );
  return Number.isFinite(d) ? d : Infinity;
}

/** float32 arithmetic on |v| ≤ 2.6 and |q| ≤ 2: a right shader is well inside this. */
export const TOLERANCE = 2e-4;

export interface WorstCase {
  readonly q: Quat4;
  readonly v: Vec3;
  readonly expected: Vec3;
  /** The captured gl_Position (x, y, z, w). */
  readonly got: readonly number[];
  readonly error: number;
}

export interface Grade {
  readonly pass: boolean;
  /** Cases within TOLERANCE, and all. */
  readonly passed: number;
  readonly total: number;
  /** Per group: random unit q, scaled q, known poses. */
  readonly groups: Readonly<Record<GradeCase['kind'], { passed: number; total: number }>>;
  readonly worst: WorstCase;
  /** The mistake the outputs match, or 'unknown' when wrong in no way recognised; null on a pass. */
  readonly mistake: Mistake | 'unknown' | 'not-finite' | null;
}

/** Whether every case of `cases` matches one of `model`'s outputs. */
function fits(
  cases: readonly GradeCase[],
  outputs: readonly (readonly number[])[],
  model: (q: Quat4, v: Vec3) => Vec3[],
  indices: readonly number[],
): boolean {
  return indices.every((i) => {
    const c = cases[i] as GradeCase;
    return model(c.q, c.v).some((p) => positionError(outputs[i] ?? [], p) <= TOLERANCE);
  });
}

/** The verdict on a shader's outputs (gl_Position per case, in `cases`' order). */
export function diagnose(
  cases: readonly GradeCase[],
  outputs: readonly (readonly number[])[],
): Grade {
  const errors = cases.map((c, i) => positionError(outputs[i] ?? [], expectedRotation(c.q, c.v)));
  const groups = {
    random: { passed: 0, total: 0 },
    scaled: { passed: 0, total: 0 },
    pose: { passed: 0, total: 0 },
  };
  let worstIndex = 0;
  errors.forEach((error, i) => {
    const group = groups[(cases[i] as GradeCase).kind];
    group.total++;
    if (error <= TOLERANCE) group.passed++;
    const worst = errors[worstIndex] as number;
    if (error > worst || (Number.isNaN(worst) && !Number.isNaN(error))) worstIndex = i;
  });
  const passed = errors.filter((e) => e <= TOLERANCE).length;
  const worstCase = cases[worstIndex] as GradeCase;
  const worst: WorstCase = {
    q: worstCase.q,
    v: worstCase.v,
    expected: expectedRotation(worstCase.q, worstCase.v),
    got: Array.from(outputs[worstIndex] ?? []),
    error: errors[worstIndex] as number,
  };
  const result = { passed, total: cases.length, groups, worst };
  if (passed === cases.length) return { ...result, pass: true, mistake: null };
  if (outputs.some((o) => o.some((c) => !Number.isFinite(c))))
    return { ...result, pass: false, mistake: 'not-finite' };

  const unit = cases.flatMap((c, i) => (c.kind === 'scaled' ? [] : [i]));
  const unitRight = unit.every((i) => (errors[i] as number) <= TOLERANCE);
  // Right for unit q: only the scaled cases fail, so q was used without normalizing.
  if (unitRight) return { ...result, pass: false, mistake: 'not-normalized' };
  // A mistake shows on the unit cases (the scaled ones may be wrong besides).
  for (const mistake of [
    'ignores-uniform',
    'inverse',
    'no-conjugate',
    'scalar-first',
    'no-factor-2',
  ] as const) {
    if (fits(cases, outputs, MISTAKES[mistake], unit)) return { ...result, pass: false, mistake };
  }
  return { ...result, pass: false, mistake: 'unknown' };
}
