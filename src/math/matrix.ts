/**
 * 3×3 rotation matrices (column-major, acting on column vectors): the checks RRᵀ = I and det R = 1
 * (lecture, "Rotações em 3D"), and the nearest rotation to a matrix that has drifted from one.
 */
import type { mat3, quat, ReadonlyMat3 } from 'gl-matrix';
import { mat3FromQuat } from './quat';

/**
 * Both ‖RRᵀ − I‖ and |det R − 1| under this: a rotation up to the rounding of typed or pasted
 * values (four decimals leave errors of about 10⁻⁴).
 */
export const ROTATION_TOLERANCE = 1e-3;

/** ‖RRᵀ − I‖ (Frobenius norm): 0 for a rotation (or any orthogonal matrix). */
export function orthogonalityError(m: ReadonlyMat3): number {
  let sum = 0;
  for (let r = 0; r < 3; r++) {
    for (let c = 0; c < 3; c++) {
      // (RRᵀ)_rc = Σ_k R_rk R_ck = row r · row c; R_rk = m[3k + r].
      let value = 0;
      for (let k = 0; k < 3; k++) value += (m[3 * k + r] as number) * (m[3 * k + c] as number);
      const difference = value - (r === c ? 1 : 0);
      sum += difference * difference;
    }
  }
  return Math.sqrt(sum);
}

/** det R, by the rule of Sarrus: 1 for a rotation, −1 for a reflection. */
export function determinant(m: ReadonlyMat3): number {
  const a = m[0],
    b = m[3],
    c = m[6];
  const d = m[1],
    e = m[4],
    f = m[7];
  const g = m[2],
    h = m[5],
    i = m[8];
  return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
}

const k = new Float64Array(16);
const vectors = new Float64Array(16);
const best: quat = new Float64Array(4);
const IDENTITY: quat = Float64Array.of(0, 0, 0, 1);

/**
 * The rotation nearest to m in the Frobenius norm (the rotation R maximizing trace(Rᵀm)), for any
 * matrix, including a sheared, scaled or reflected one. Bar-Itzhack's method ("New method for
 * extracting the quaternion from a rotation matrix", J. Guidance 23(6), 2000): the quaternion is the
 * eigenvector of the largest eigenvalue of a symmetric 4×4 matrix built from m, found here by Jacobi
 * rotations. A zero matrix gives the identity.
 */
export function reorthonormalize(out: mat3, m: ReadonlyMat3): mat3 {
  const m00 = m[0],
    m10 = m[1],
    m20 = m[2];
  const m01 = m[3],
    m11 = m[4],
    m21 = m[5];
  const m02 = m[6],
    m12 = m[7],
    m22 = m[8];
  // Symmetric K (row-major), quaternion order (x, y, z, w).
  k[0] = m00 - m11 - m22;
  k[1] = k[4] = m01 + m10;
  k[2] = k[8] = m02 + m20;
  k[3] = k[12] = m21 - m12;
  k[5] = m11 - m00 - m22;
  k[6] = k[9] = m12 + m21;
  k[7] = k[13] = m02 - m20;
  k[10] = m22 - m00 - m11;
  k[11] = k[14] = m10 - m01;
  k[15] = m00 + m11 + m22;
  // Scale K to entries of order 1: eigenvectors do not change, and the stopping test below is then
  // right for matrices of any size (a matrix scaled by 1e-16 would otherwise stop at once).
  let largest = 0;
  for (let i = 0; i < 16; i++) largest = Math.max(largest, Math.abs(k[i] as number));
  if (!(largest > 0) || !Number.isFinite(largest)) return mat3FromQuat(out, IDENTITY);
  for (let i = 0; i < 16; i++) k[i] = (k[i] as number) / largest;
  jacobiEigen(k, vectors);
  let index = 3;
  for (let i = 0; i < 4; i++) if ((k[i * 5] as number) > (k[index * 5] as number)) index = i;
  for (let r = 0; r < 4; r++) best[r] = vectors[r * 4 + index] as number;
  return mat3FromQuat(out, best);
}

/**
 * Diagonalizes the symmetric 4×4 matrix a (row-major) in place by cyclic Jacobi rotations; the
 * eigenvalues end on its diagonal and the eigenvectors in the columns of v.
 */
function jacobiEigen(a: Float64Array, v: Float64Array): void {
  v.fill(0);
  v[0] = v[5] = v[10] = v[15] = 1;
  for (let sweep = 0; sweep < 50; sweep++) {
    let off = 0;
    for (let p = 0; p < 4; p++)
      for (let q = p + 1; q < 4; q++) off += (a[p * 4 + q] as number) ** 2;
    if (off < 1e-30) return;
    for (let p = 0; p < 4; p++) {
      for (let q = p + 1; q < 4; q++) {
        const apq = a[p * 4 + q] as number;
        if (Math.abs(apq) < 1e-300) continue;
        const app = a[p * 5] as number;
        const aqq = a[q * 5] as number;
        // The rotation angle that zeroes a[p][q] (Golub and Van Loan, Algorithm 8.4.2).
        const theta = (aqq - app) / (2 * apq);
        const t = Math.sign(theta || 1) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
        const c = 1 / Math.sqrt(t * t + 1);
        const s = t * c;
        for (let r = 0; r < 4; r++) {
          const arp = a[r * 4 + p] as number;
          const arq = a[r * 4 + q] as number;
          a[r * 4 + p] = c * arp - s * arq;
          a[r * 4 + q] = s * arp + c * arq;
        }
        for (let r = 0; r < 4; r++) {
          const apr = a[p * 4 + r] as number;
          const aqr = a[q * 4 + r] as number;
          a[p * 4 + r] = c * apr - s * aqr;
          a[q * 4 + r] = s * apr + c * aqr;
        }
        for (let r = 0; r < 4; r++) {
          const vrp = v[r * 4 + p] as number;
          const vrq = v[r * 4 + q] as number;
          v[r * 4 + p] = c * vrp - s * vrq;
          v[r * 4 + q] = s * vrp + c * vrq;
        }
      }
    }
  }
}
