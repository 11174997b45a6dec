/**
 * Sequences of elementary rotations (lecture, "Comutatividade", "Equivalências", "Ordem das
 * rotações"): a list of turns about coordinate axes, in the order they are applied, read either
 * about the fixed world axes or about the body's moving axes.
 *
 *   world (extrinsic) [R₁, R₂, …, Rₙ]:  R = Rₙ ⋯ R₂ R₁   (each new turn multiplies on the left)
 *   body  (intrinsic) [R₁, R₂, …, Rₙ]:  R = R₁ R₂ ⋯ Rₙ   (each new turn multiplies on the right)
 *
 * So a body reading equals the world reading of the same turns in reverse order; with three turns
 * these are SciPy's intrinsic 'XYZ' (a, b, c) and extrinsic 'zyx' (c, b, a).
 */
import type { mat3, quat, ReadonlyMat3, vec3 } from 'gl-matrix';
import {
  isEulerSequence,
  mat3FromAxisIndex,
  quatFromAxisIndex,
  type AxisIndex,
  type EulerSequence,
} from './euler';
import { hamilton, identityQuat, rotateVec3 } from './quat';

/** One turn about a coordinate axis. */
export interface ElementaryRotation {
  readonly axis: AxisIndex;
  readonly angleInRadians: number;
}

/** About which axes a sequence's turns are read. */
export type AxisFrame = 'world' | 'body';

const turn: quat = new Float64Array(4);
const E: readonly (readonly [number, number, number])[] = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

/**
 * The orientation after `progress` turns of the sequence (default: all of them): 1.5 means the
 * first turn done and half of the second (half its angle). Progress is clamped to [0, n].
 */
export function quatFromSequence(
  out: quat,
  steps: readonly ElementaryRotation[],
  frame: AxisFrame,
  progress: number = steps.length,
): quat {
  identityQuat(out);
  const p = Number.isFinite(progress) ? Math.min(Math.max(progress, 0), steps.length) : 0;
  for (let i = 0; i < steps.length && i < p; i++) {
    const step = steps[i] as ElementaryRotation;
    const fraction = Math.min(1, p - i);
    quatFromAxisIndex(turn, step.axis, step.angleInRadians * fraction);
    if (frame === 'world') hamilton(out, turn, out);
    else hamilton(out, out, turn);
  }
  return out;
}

const before: quat = new Float64Array(4);

/**
 * The axis (a unit vector in world coordinates) that turn `index` (0-based) is about. In the world
 * reading it is the coordinate axis itself; in the body reading it is that axis of the body as the
 * earlier turns left it (the turn itself does not move its own axis).
 */
export function turningAxis(
  out: vec3,
  steps: readonly ElementaryRotation[],
  frame: AxisFrame,
  index: number,
): vec3 {
  const step = steps[index];
  const e = E[step?.axis ?? 0] as readonly [number, number, number];
  if (frame === 'world' || !step) {
    out[0] = e[0];
    out[1] = e[1];
    out[2] = e[2];
    return out;
  }
  return rotateVec3(out, quatFromSequence(before, steps, 'body', index), e);
}

const factor: mat3 = new Float64Array(9);

/**
 * The matrix of the whole sequence, multiplied out factor by factor from the elementary matrices
 * (as the lecture does by hand), rather than through a quaternion.
 */
export function mat3FromSequence(
  out: mat3,
  steps: readonly ElementaryRotation[],
  frame: AxisFrame,
): mat3 {
  for (let i = 0; i < 9; i++) out[i] = i % 4 === 0 ? 1 : 0;
  for (const step of steps) {
    mat3FromAxisIndex(factor, step.axis, step.angleInRadians);
    if (frame === 'world') multiplyMat3(out, factor, out);
    else multiplyMat3(out, out, factor);
  }
  return out;
}

/** The same turns in reverse order (the other reading of the same rotation). */
export function reversedSequence(steps: readonly ElementaryRotation[]): ElementaryRotation[] {
  return [...steps].reverse();
}

/**
 * The Euler convention (SciPy's name) a sequence is, or null: three turns with no two successive
 * about the same axis; upper case for the body reading (intrinsic), lower case for world
 * (extrinsic). Its angles are the turns' angles in order.
 */
export function sequenceConvention(
  steps: readonly ElementaryRotation[],
  frame: AxisFrame,
): EulerSequence | null {
  if (steps.length !== 3) return null;
  const letters = steps.map((s) => 'xyz'[s.axis]).join('');
  const name = frame === 'body' ? letters.toUpperCase() : letters;
  return isEulerSequence(name) ? name : null;
}

/**
 * ‖A − B‖ in the Frobenius norm (the square root of the sum of squared entry differences). For two
 * rotations it is 2√2 sin(φ/2), φ the angle of the rotation that takes one to the other.
 */
export function frobeniusDistance(a: ReadonlyMat3, b: ReadonlyMat3): number {
  let sum = 0;
  for (let i = 0; i < 9; i++) {
    const d = (a[i] as number) - (b[i] as number);
    sum += d * d;
  }
  return Math.sqrt(sum);
}

/** Whether two matrices are the same rotation to within `tolerance` in the Frobenius norm. */
export function sameOrientation(a: ReadonlyMat3, b: ReadonlyMat3, tolerance = 1e-9): boolean {
  return frobeniusDistance(a, b) < tolerance;
}

/** The product out = a b of two column-major 3×3 matrices (out may alias either). */
export function multiplyMat3(out: mat3, a: ReadonlyMat3, b: ReadonlyMat3): mat3 {
  const a00 = a[0],
    a10 = a[1],
    a20 = a[2],
    a01 = a[3],
    a11 = a[4],
    a21 = a[5],
    a02 = a[6],
    a12 = a[7],
    a22 = a[8];
  const b00 = b[0],
    b10 = b[1],
    b20 = b[2],
    b01 = b[3],
    b11 = b[4],
    b21 = b[5],
    b02 = b[6],
    b12 = b[7],
    b22 = b[8];
  out[0] = a00 * b00 + a01 * b10 + a02 * b20;
  out[1] = a10 * b00 + a11 * b10 + a12 * b20;
  out[2] = a20 * b00 + a21 * b10 + a22 * b20;
  out[3] = a00 * b01 + a01 * b11 + a02 * b21;
  out[4] = a10 * b01 + a11 * b11 + a12 * b21;
  out[5] = a20 * b01 + a21 * b11 + a22 * b21;
  out[6] = a00 * b02 + a01 * b12 + a02 * b22;
  out[7] = a10 * b02 + a11 * b12 + a12 * b22;
  out[8] = a20 * b02 + a21 * b12 + a22 * b22;
  return out;
}
