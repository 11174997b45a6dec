/**
 * Symbolic products of elementary rotations, for showing how an Euler-angle matrix is built.
 *
 * Each entry of a product of elementary rotations Ra(θ1)·Rb(θ2)·Rc(θ3) is a polynomial in
 * c_i = cos θ_i and s_i = sin θ_i with integer coefficients, and every monomial holds at most one
 * factor per angle (each angle lives in one factor). That is all this module needs: a monomial is
 * a string of factors such as "c1s2c3", a polynomial is a list of (coefficient, monomial) terms.
 * Not a hot path: it allocates freely and is used to draw the formula beside the live numbers.
 */
import { isIntrinsic, sequenceAxes, type AxisIndex, type EulerSequence } from './euler';

/** One term: coefficient times the product of its factors, e.g. −1·c1s2. */
export interface Term {
  readonly coefficient: number;
  /** Factors in angle order, each 'c' or 's' followed by the angle's number: "c1s2". */
  readonly monomial: string;
}

export type Polynomial = readonly Term[];

/** A 3×3 matrix of polynomials, row-major (as it is read and written on paper). */
export type SymbolicMatrix = readonly (readonly [Polynomial, Polynomial, Polynomial])[];

const constant = (value: number): Polynomial =>
  value === 0 ? [] : [{ coefficient: value, monomial: '' }];
const factor = (coefficient: number, monomial: string): Polynomial => [{ coefficient, monomial }];

/**
 * The elementary rotation about `axis` by angle number `angle` (1, 2, 3), in the column-vector
 * form the site uses: Rx = [[1,0,0],[0,c,−s],[0,s,c]] and its cyclic relatives.
 */
export function symbolicElementary(axis: AxisIndex, angle: number): SymbolicMatrix {
  const c = factor(1, `c${angle}`);
  const s = factor(1, `s${angle}`);
  const minusS = factor(-1, `s${angle}`);
  const one = constant(1);
  const zero = constant(0);
  if (axis === 0) {
    return [
      [one, zero, zero],
      [zero, c, minusS],
      [zero, s, c],
    ];
  }
  if (axis === 1) {
    return [
      [c, zero, s],
      [zero, one, zero],
      [minusS, zero, c],
    ];
  }
  return [
    [c, minusS, zero],
    [s, c, zero],
    [zero, zero, one],
  ];
}

/** Factors of a monomial in a fixed order (by angle number), so equal monomials compare equal. */
function joinMonomials(a: string, b: string): string {
  const factors = `${a}${b}`.match(/[cs]\d/g) ?? [];
  return factors.sort((x, y) => Number(x[1]) - Number(y[1])).join('');
}

function multiplyPolynomials(a: Polynomial, b: Polynomial): Term[] {
  const terms: Term[] = [];
  for (const x of a)
    for (const y of b)
      terms.push({
        coefficient: x.coefficient * y.coefficient,
        monomial: joinMonomials(x.monomial, y.monomial),
      });
  return terms;
}

/** Sums like terms and drops the ones that cancel, keeping the order in which terms first appear. */
function collect(terms: readonly Term[]): Term[] {
  const sums = new Map<string, number>();
  for (const term of terms)
    sums.set(term.monomial, (sums.get(term.monomial) ?? 0) + term.coefficient);
  return [...sums]
    .filter(([, coefficient]) => coefficient !== 0)
    .map(([monomial, coefficient]) => ({ coefficient, monomial }));
}

/** A matrix whose entry (r, c) is `entry(r, c)`. */
function buildMatrix(entry: (row: number, column: number) => Polynomial): SymbolicMatrix {
  const row = (r: number): [Polynomial, Polynomial, Polynomial] => [
    entry(r, 0),
    entry(r, 1),
    entry(r, 2),
  ];
  return [row(0), row(1), row(2)];
}

const at = (m: SymbolicMatrix, r: number, c: number): Polynomial => m[r]?.[c] ?? [];

/** The matrix product a·b. */
export function symbolicMultiply(a: SymbolicMatrix, b: SymbolicMatrix): SymbolicMatrix {
  return buildMatrix((r, c) =>
    collect([0, 1, 2].flatMap((k) => multiplyPolynomials(at(a, r, k), at(b, k, c)))),
  );
}

/** The transpose: what a row-vector text writes for the same rotation. */
export function symbolicTranspose(m: SymbolicMatrix): SymbolicMatrix {
  return buildMatrix((r, c) => at(m, c, r));
}

/** The product of the matrices in order, left to right. */
export function symbolicProduct(factors: readonly SymbolicMatrix[]): SymbolicMatrix {
  return factors.reduce((product, next) => symbolicMultiply(product, next));
}

/** The value of a polynomial for the given angles (radians; angle n is `anglesInRadians[n − 1]`). */
export function evaluatePolynomial(p: Polynomial, anglesInRadians: ArrayLike<number>): number {
  let sum = 0;
  for (const term of p) {
    let value = term.coefficient;
    for (const [, kind, index] of term.monomial.matchAll(/([cs])(\d)/g)) {
      const angle = anglesInRadians[Number(index) - 1] as number;
      value *= kind === 'c' ? Math.cos(angle) : Math.sin(angle);
    }
    sum += value;
  }
  return sum;
}

const SUBSCRIPTS = '₀₁₂₃₄₅₆₇₈₉';

/**
 * A polynomial as it is written: "s₁s₃ − c₁s₂c₃", "−c₂s₃", "1", "0". `names` replaces the angle
 * numbers (e.g. { 1: 'x' } writes c_x as "cₓ"); by default the numbers become subscripts.
 */
export function formatPolynomial(
  p: Polynomial,
  names: Readonly<Record<number, string>> = {},
): string {
  if (p.length === 0) return '0';
  // Shorter terms first, and a positive term in front when there is one: "c₁c₃ − s₁s₂s₃".
  const ordered = [...p].sort((a, b) => a.monomial.length - b.monomial.length);
  const positive = ordered.findIndex((term) => term.coefficient > 0);
  if (positive > 0) ordered.unshift(...ordered.splice(positive, 1));
  return ordered
    .map((term, i) => {
      const magnitude = Math.abs(term.coefficient);
      const body =
        term.monomial.replace(/([cs])(\d)/g, (_, kind: string, index: string) => {
          const name = names[Number(index)];
          return `${kind}${name ?? (SUBSCRIPTS[Number(index)] as string)}`;
        }) || '1';
      const scaled =
        magnitude === 1 ? body : term.monomial ? `${magnitude}${body}` : `${magnitude}`;
      const sign = term.coefficient < 0 ? '−' : '+';
      if (i === 0) return term.coefficient < 0 ? `−${scaled}` : scaled;
      return ` ${sign} ${scaled}`;
    })
    .join('');
}

/** One factor of an Euler product: the elementary rotation about `axis` by angle number `angle`. */
export interface EulerFactor {
  readonly axis: AxisIndex;
  readonly angle: 1 | 2 | 3;
}

/**
 * The factors of an Euler convention in matrix order (left to right), as SciPy reads the sequence:
 * intrinsic "XYZ" (θ1, θ2, θ3) is Rx(θ1)·Ry(θ2)·Rz(θ3); extrinsic "xyz" is Rz(θ3)·Ry(θ2)·Rx(θ1).
 */
export function eulerFactors(seq: EulerSequence): readonly [EulerFactor, EulerFactor, EulerFactor] {
  const [a, b, c] = sequenceAxes(seq);
  const inOrder: [EulerFactor, EulerFactor, EulerFactor] = [
    { axis: a, angle: 1 },
    { axis: b, angle: 2 },
    { axis: c, angle: 3 },
  ];
  return isIntrinsic(seq) ? inOrder : [inOrder[2], inOrder[1], inOrder[0]];
}

/** The symbolic matrix of an Euler convention: the product of its elementary rotations. */
export function symbolicEuler(seq: EulerSequence): SymbolicMatrix {
  return symbolicProduct(eulerFactors(seq).map((f) => symbolicElementary(f.axis, f.angle)));
}
