import { describe, expect, it } from 'vitest';
import {
  formatAngle,
  formatNumber,
  formatScientific,
  parseTypedNumber,
  radiansToUnits,
  unitsToRadians,
} from '../../../src/ui/format';

describe('numbers as the reader sees them', () => {
  it('use the language’s decimal mark and a true minus, never −0', () => {
    expect(formatNumber(0.5, 2, 'pt')).toBe('0,50');
    expect(formatNumber(0.5, 2, 'en')).toBe('0.50');
    expect(formatNumber(-1.25, 2, 'en')).toBe('−1.25');
    expect(formatNumber(-0.0001, 3, 'pt')).toBe('0,000');
    expect(formatNumber(-0, 1, 'en')).toBe('0.0');
    expect(formatNumber(Number.NaN, 2, 'en')).toBe('—');
  });

  it('show angles in the chosen units', () => {
    expect(formatAngle(Math.PI / 4, 'deg', 'pt')).toBe('45,0°');
    expect(formatAngle(Math.PI / 4, 'rad', 'en')).toBe('0.785 rad');
    expect(unitsToRadians(radiansToUnits(1.234, 'deg'), 'deg')).toBeCloseTo(1.234, 14);
  });

  it('read typed numbers in either notation and refuse the rest', () => {
    expect(parseTypedNumber('0,5')).toBe(0.5);
    expect(parseTypedNumber(' −12.5 ')).toBe(-12.5);
    expect(parseTypedNumber('1e-3')).toBe(0.001);
    for (const bad of ['', 'abc', '1,2,3', '--1', '1e999x', '∞'])
      expect(parseTypedNumber(bad)).toBeNaN();
  });
});

describe('scientific notation', () => {
  it('writes small and large numbers with a superscript exponent, in the reader’s notation', () => {
    expect(formatScientific(3.456e-4, 1, 'pt')).toBe('3,5·10⁻⁴');
    expect(formatScientific(3.456e-4, 1, 'en')).toBe('3.5·10⁻⁴');
    expect(formatScientific(-2e12, 0, 'en')).toBe('−2·10¹²');
    // Rounding that carries into the exponent: 9.96 → 1.0·10¹.
    expect(formatScientific(9.96, 1, 'en')).toBe('1.0·10¹');
    expect(formatScientific(0, 1, 'en')).toBe('0');
    expect(formatScientific(Number.NaN, 1, 'en')).toBe('—');
  });
});
