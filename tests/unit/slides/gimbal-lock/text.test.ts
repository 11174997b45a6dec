/**
 * The gimbal-lock slide writes the lecture's general Z₁X₂Z₃ matrix and its β = 0 case in the
 * lecture's notation (c₁ = cos α, s₂ = sin β, …): both are read back from the slide's text and
 * checked against the site's own symbolic product and its numbers, in both languages.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { mat3FromEuler, symbolicEuler, type Polynomial } from '../../../../src/math';

const text = readFileSync(
  fileURLToPath(new URL('../../../../src/slides/gimbal-lock/text.md', import.meta.url)),
  'utf8',
);
const languages = text.split(/^::: (?=pt|en)/m).filter((block) => block.trim());

/** The rows of the first bmatrix after `prefix`, each cell as its TeX source. */
function matrixAfter(block: string, prefix: string): string[][] {
  const start = block.indexOf(prefix);
  expect(start, `“${prefix}” in the slide`).toBeGreaterThanOrEqual(0);
  const open = block.indexOf('\\begin{bmatrix}', start) + '\\begin{bmatrix}'.length;
  const close = block.indexOf('\\end{bmatrix}', open);
  return block
    .slice(open, close)
    .split('\\\\')
    .map((row) => row.split('&').map((cell) => cell.trim()));
}

/** A cell such as "c_1 c_3 - c_2 s_1 s_3" as a map from sorted monomial ("c1c3") to coefficient. */
function parseCell(cell: string): Map<string, number> {
  const terms = new Map<string, number>();
  for (const raw of cell.replace(/\s+/g, '').split(/(?=[+-])/)) {
    if (raw === '0') continue;
    const sign = raw.startsWith('-') ? -1 : 1;
    const body = raw.replace(/^[+-]/, '');
    const factors = body === '1' ? [] : (body.match(/[cs]_\d/g) ?? []);
    expect(factors.join(''), `the term “${raw}”`).toBe(body === '1' ? '' : body);
    const monomial = factors
      .map((f) => f.replace('_', ''))
      .sort((a, b) => Number(a[1]) - Number(b[1]))
      .join('');
    terms.set(monomial, (terms.get(monomial) ?? 0) + sign);
  }
  return terms;
}

const asMap = (p: Polynomial) => new Map(p.map((term) => [term.monomial, term.coefficient]));

describe.each(languages.map((block) => [block.slice(0, 2), block]))('the %s text', (_, block) => {
  it('writes Z₁X₂Z₃ as the site’s symbolic Rz(α) Rx(β) Rz(γ), entry by entry', () => {
    const written = matrixAfter(block, 'Z_1 X_2 Z_3 =');
    const site = symbolicEuler('ZXZ');
    for (let r = 0; r < 3; r++)
      for (let c = 0; c < 3; c++)
        expect(parseCell(written[r]![c]!), `entry (${r + 1}, ${c + 1})`).toEqual(
          asMap(site[r]![c]!),
        );
  });

  it('gives the same numbers as mat3FromEuler, in general and at β = 0', () => {
    const evaluate = (cell: string, angles: readonly number[]) => {
      let sum = 0;
      for (const [monomial, coefficient] of parseCell(cell)) {
        let value = coefficient;
        for (const [, kind, index] of monomial.matchAll(/([cs])(\d)/g)) {
          const angle = angles[Number(index) - 1]!;
          value *= kind === 'c' ? Math.cos(angle) : Math.sin(angle);
        }
        sum += value;
      }
      return sum;
    };
    const m = new Float64Array(9);
    for (const [prefix, angles] of [
      ['Z_1 X_2 Z_3 =', [0.7, -1.2, 2.5]],
      ['R_x(0)\\,R_z(\\gamma) =', [0.7, 0, 2.5]],
    ] as const) {
      const written = matrixAfter(block, prefix);
      mat3FromEuler(m, angles, 'ZXZ');
      for (let r = 0; r < 3; r++)
        for (let c = 0; c < 3; c++)
          expect(evaluate(written[r]![c]!, angles), `${prefix} (${r + 1}, ${c + 1})`).toBeCloseTo(
            m[3 * c + r]!,
            12,
          );
    }
  });
});

it('the slide has both languages', () => {
  expect(languages.map((block) => block.slice(0, 2))).toEqual(['pt', 'en']);
});
