/**
 * Numerical drift of a rotation matrix kept in float32, as a GPU or a float pipeline keeps it: a
 * fixed small rotation S applied N times, R ← S R, every product and every sum rounded to float32
 * (IEEE single precision without fused multiply–add; a GPU's FMA rounds a little less often, not
 * differently in kind). One copy is never repaired; the other is replaced by its nearest rotation
 * every k steps (`reorthonormalize`, computed in double and stored back in float32).
 *
 * Pure math, no DOM: the page runs it in slices (`advance`) so a long run never blocks.
 */
import type { ReadonlyVec3 } from 'gl-matrix';
import { determinant, orthogonalityError, reorthonormalize } from '../../math/matrix';
import { mat3FromQuat, quatFromAxisAngle, quatFromMat3 } from '../../math/quat';
import { rotationAngleBetween } from '../../math/sphere';

const f = Math.fround;

/**
 * out = a b for column-major 3×3 matrices, in float32 arithmetic: each entry is
 * ((a_r0 b_0c + a_r1 b_1c) + a_r2 b_2c) with every product and every sum rounded to float32.
 * (A product of two float32 numbers is exact in double, and so is the sum of two unless their
 * exponents differ so much that float32 would drop the smaller anyway, so rounding each double
 * result with Math.fround gives exactly float32's result.) out may be a or b.
 */
export function multiplyFloat32(out: Float32Array, a: Float32Array, b: Float32Array): Float32Array {
  const a00 = a[0] as number,
    a10 = a[1] as number,
    a20 = a[2] as number,
    a01 = a[3] as number,
    a11 = a[4] as number,
    a21 = a[5] as number,
    a02 = a[6] as number,
    a12 = a[7] as number,
    a22 = a[8] as number;
  for (let c = 0; c < 3; c++) {
    const b0 = b[3 * c] as number,
      b1 = b[3 * c + 1] as number,
      b2 = b[3 * c + 2] as number;
    out[3 * c] = f(f(f(a00 * b0) + f(a01 * b1)) + f(a02 * b2));
    out[3 * c + 1] = f(f(f(a10 * b0) + f(a11 * b1)) + f(a12 * b2));
    out[3 * c + 2] = f(f(f(a20 * b0) + f(a21 * b1)) + f(a22 * b2));
  }
  return out;
}

/** What one run composes. */
export interface DriftSettings {
  /** The angle of the small rotation S, radians. */
  readonly stepAngle: number;
  /** Its axis (need not be unit). */
  readonly axis: ReadonlyVec3;
  /** N, how many times S is applied. */
  readonly steps: number;
  /** k: the repaired copy is re-orthonormalized every k steps. */
  readonly every: number;
  /** How many points each curve gets, evenly spaced over 1..N. */
  readonly samples: number;
}

/** The errors of one matrix at one step n. */
export interface DriftErrors {
  /** ‖R Rᵀ − I‖ (Frobenius). */
  readonly orthogonality: number;
  /** |det R − 1|. */
  readonly determinant: number;
  /** The angle between R's nearest rotation and the exact rotation by n·θ (radians). */
  readonly angle: number;
}

/** The curves so far: the step numbers, and each copy's errors there. */
export interface DriftCurves {
  readonly n: number[];
  readonly raw: DriftErrors[];
  readonly repaired: DriftErrors[];
}

/** A run of N float32 steps, done a slice at a time. */
export class DriftRun {
  /** The step S, rounded to float32 once, as a program would upload it. */
  readonly step = new Float32Array(9);
  readonly raw = new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  readonly repaired = new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  readonly curves: DriftCurves = { n: [], raw: [], repaired: [] };
  /** Steps done so far. */
  done = 0;
  private readonly scratch = new Float64Array(9);
  private readonly q = new Float64Array(4);
  private readonly exact = new Float64Array(4);
  private readonly sampleAt: number[];
  private nextSample = 0;

  constructor(readonly settings: DriftSettings) {
    const { stepAngle, axis, steps, samples } = settings;
    this.step.set(mat3FromQuat(this.scratch, quatFromAxisAngle(this.q, axis, stepAngle)));
    const count = Math.max(1, Math.min(samples, steps));
    this.sampleAt = Array.from({ length: count }, (_, i) =>
      Math.max(1, Math.round(((i + 1) * steps) / count)),
    );
  }

  get finished(): boolean {
    return this.done >= this.settings.steps;
  }

  /** Applies up to `maxSteps` more steps; returns whether the run is finished. */
  advance(maxSteps: number): boolean {
    const { steps, every } = this.settings;
    const end = Math.min(steps, this.done + maxSteps);
    while (this.done < end) {
      // Up to the next sample (or the slice's end), without a test per step beyond the repair's.
      const target = Math.min(end, this.sampleAt[this.nextSample] ?? end);
      for (let n = this.done + 1; n <= target; n++) {
        multiplyFloat32(this.raw, this.step, this.raw);
        multiplyFloat32(this.repaired, this.step, this.repaired);
        if (n % every === 0) this.repaired.set(reorthonormalize(this.scratch, this.repaired));
      }
      this.done = target;
      if (this.done === this.sampleAt[this.nextSample]) {
        this.record(this.done);
        this.nextSample++;
      }
    }
    return this.finished;
  }

  /** The errors of a matrix after n steps. */
  errors(m: Float32Array, n: number): DriftErrors {
    const { stepAngle, axis } = this.settings;
    quatFromMat3(this.q, reorthonormalize(this.scratch, m));
    quatFromAxisAngle(this.exact, axis, (n * stepAngle) % (4 * Math.PI));
    return {
      orthogonality: orthogonalityError(m),
      determinant: Math.abs(determinant(m) - 1),
      angle: rotationAngleBetween(this.q, this.exact),
    };
  }

  private record(n: number): void {
    this.curves.n.push(n);
    this.curves.raw.push(this.errors(this.raw, n));
    this.curves.repaired.push(this.errors(this.repaired, n));
  }
}
