/**
 * Quaternions as numbers (lecture, "Quatérnios" and "Produto entre quatérnios"): the products of
 * the four units 1, i, j, k, and the Hamilton product written out as the lecture's sixteen terms.
 *
 * The units are indexed in the lecture's order, scalar first: 0 = 1, 1 = i, 2 = j, 3 = k. So is
 * a "component index" here: component 0 is the scalar q0 (gl-matrix's q[3]), 1..3 are q1..q3
 * (gl-matrix's q[0..2]).
 */
import type { quat, ReadonlyQuat } from 'gl-matrix';

/** 0 = 1, 1 = i, 2 = j, 3 = k. */
export type UnitIndex = 0 | 1 | 2 | 3;

export const UNIT_INDICES: readonly UnitIndex[] = [0, 1, 2, 3];

/** The units' names, by index. */
export const UNIT_NAMES = ['1', 'i', 'j', 'k'] as const;

/** The product of two units: always ± a unit. */
export interface UnitProduct {
  readonly sign: 1 | -1;
  readonly unit: UnitIndex;
}

// Hamilton's rules i² = j² = k² = ijk = −1, read as a table, row × column: ij = k = −ji,
// jk = i = −kj, ki = j = −ik, and 1 times anything is that thing.
const TABLE: readonly (readonly UnitProduct[])[] = [
  [
    { sign: 1, unit: 0 },
    { sign: 1, unit: 1 },
    { sign: 1, unit: 2 },
    { sign: 1, unit: 3 },
  ],
  [
    { sign: 1, unit: 1 },
    { sign: -1, unit: 0 },
    { sign: 1, unit: 3 },
    { sign: -1, unit: 2 },
  ],
  [
    { sign: 1, unit: 2 },
    { sign: -1, unit: 3 },
    { sign: -1, unit: 0 },
    { sign: 1, unit: 1 },
  ],
  [
    { sign: 1, unit: 3 },
    { sign: 1, unit: 2 },
    { sign: -1, unit: 1 },
    { sign: -1, unit: 0 },
  ],
];

/** The product a·b of two units (a on the left), e.g. i·j = +k, j·i = −k, i·i = −1. */
export function unitProduct(a: UnitIndex, b: UnitIndex): UnitProduct {
  return (TABLE[a] as readonly UnitProduct[])[b] as UnitProduct;
}

/** "k", "−k", "−1": a unit product as the lecture writes it (true minus sign). */
export function formatUnitProduct(product: UnitProduct): string {
  return `${product.sign < 0 ? '−' : ''}${UNIT_NAMES[product.unit]}`;
}

/** Component `index` of q in the lecture's order (0 = the scalar q0). */
export function lectureComponent(q: ReadonlyQuat, index: UnitIndex): number {
  return index === 0 ? q[3] : (q[index - 1] as number);
}

/** Sets component `index` of out in the lecture's order (0 = the scalar q0). */
export function setLectureComponent(out: quat, index: UnitIndex, value: number): quat {
  out[index === 0 ? 3 : index - 1] = value;
  return out;
}

/** One of the sixteen terms of (p0 + p1 i + p2 j + p3 k)(q0 + q1 i + q2 j + q3 k). */
export interface ProductTerm {
  /** Which component of p (lecture order). */
  readonly a: UnitIndex;
  /** Which component of q (lecture order). */
  readonly b: UnitIndex;
  /** p_a q_b. */
  readonly coefficient: number;
  /** The units' product: ± the unit the term lands on. */
  readonly product: UnitProduct;
  /** sign · p_a q_b: what the term adds to the component `product.unit` of pq. */
  readonly value: number;
}

/**
 * The sixteen terms of p q, row by row as the lecture writes them (p0 q0, p0 q1 i, …, p1 q3 ik, …,
 * p3 q3 k²). The lecture's second row has "p1q3 jk": erratum 4, it is p1q3 ik = −p1q3 j.
 * Allocates (for display, not for a hot path).
 */
export function productTerms(p: ReadonlyQuat, q: ReadonlyQuat): ProductTerm[] {
  const terms: ProductTerm[] = [];
  for (const a of UNIT_INDICES) {
    for (const b of UNIT_INDICES) {
      const coefficient = lectureComponent(p, a) * lectureComponent(q, b);
      const product = unitProduct(a, b);
      terms.push({ a, b, coefficient, product, value: product.sign * coefficient });
    }
  }
  return terms;
}

/** out = the sum of the terms, each added to the component its unit names (gl-matrix order). */
export function sumTerms(out: quat, terms: readonly ProductTerm[]): quat {
  out[0] = 0;
  out[1] = 0;
  out[2] = 0;
  out[3] = 0;
  for (const term of terms) {
    const i = term.product.unit === 0 ? 3 : term.product.unit - 1;
    out[i] = (out[i] as number) + term.value;
  }
  return out;
}
