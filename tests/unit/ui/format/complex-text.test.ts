import { describe, expect, it } from 'vitest';
import { formatComplex, snapComplex } from '../../../../src/ui/format/complex-text';

describe('complex numbers as text', () => {
  it('writes a + bi with the sign between the parts, in the reader’s notation', () => {
    expect(formatComplex([1.5, 0.5], 2, 'pt')).toBe('1,50 + 0,50i');
    expect(formatComplex([0.25, -1.75], 2, 'en')).toBe('0.25 − 1.75i');
    expect(formatComplex([-1, 0], 1, 'en')).toBe('−1.0 + 0.0i');
    // A tiny negative part shown as zero gets a plus, not "− 0,00i".
    expect(formatComplex([1, -0.0001], 2, 'pt')).toBe('1,00 + 0,00i');
  });

  it('snaps to decimal steps exactly, as the URL writes them', () => {
    expect(snapComplex([1.234567, -0.004], 0.01)).toEqual([1.23, 0]);
    expect(snapComplex([0.1 + 0.2, 1 / 3], 0.0001)).toEqual([0.3, 0.3333]);
    expect(String(snapComplex([1.005, 2.675], 0.01)[0])).toMatch(/^1(\.0\d?)?$/);
    expect(snapComplex([0.7, 0.2], 0.25)).toEqual([0.75, 0.25]);
  });
});
