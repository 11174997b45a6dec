import { describe, expect, it } from 'vitest';
import {
  formatAngle,
  formatCount,
  formatFixed,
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

describe('the written-out formatter against Intl.NumberFormat', () => {
  const LOCALES = { pt: 'pt-BR', en: 'en-US' } as const;
  const formats = new Map<string, Intl.NumberFormat>();
  const intl = (value: number, digits: number, language: 'pt' | 'en', grouping: boolean) => {
    const key = `${language} ${digits} ${grouping}`;
    let format = formats.get(key);
    if (!format) {
      format = new Intl.NumberFormat(LOCALES[language], {
        minimumFractionDigits: digits,
        maximumFractionDigits: digits,
        useGrouping: grouping,
      });
      formats.set(key, format);
    }
    return format.format(value);
  };
  // A fixed sequence (no Math.random), so a failure names a number that fails every time.
  let seed = 12345;
  const next = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;

  it('matches it digit for digit on ties, tiny, huge and random numbers, in both notations', () => {
    const values = [
      0,
      1,
      -1,
      0.5,
      -0.5,
      1.0005,
      2.675,
      1.005,
      0.0005,
      -0.0005,
      0.00049999,
      0.0006,
      9.9995,
      999.9995,
      99.5,
      0.95,
      1e-7,
      2.5e-7,
      -3e-12,
      123456789.12345,
      1e21,
      1.5e22,
      0.1 + 0.2,
      Math.PI,
      -Math.E,
      Number.MAX_SAFE_INTEGER,
      Number.MIN_VALUE,
      1 / 3,
      -2 / 3,
    ];
    for (let i = 0; i < 3000; i++) {
      const magnitude = 10 ** Math.floor(next() * 16 - 8);
      values.push((next() - 0.5) * magnitude);
      // Ties at the last kept decimal, where rounding modes differ.
      values.push(Math.round(next() * 1e6) / 1e4 + 0.00005);
    }
    let compared = 0;
    for (const value of values)
      for (const digits of [0, 1, 2, 3, 4, 6, 12])
        for (const language of ['pt', 'en'] as const)
          for (const grouping of [false, true]) {
            expect(formatFixed(value, digits, language, grouping), `${value} to ${digits}`).toBe(
              intl(value, digits, language, grouping),
            );
            compared++;
          }
    expect(compared).toBe(values.length * 28);
  });

  it('rounds on the shortest decimal, as a reader expects, not on the binary value', () => {
    expect(formatFixed(1.0005, 3, 'en')).toBe('1.001');
    expect((1.0005).toFixed(3)).toBe('1.000');
    expect(formatFixed(999.9995, 3, 'pt')).toBe('1000,000');
    expect(formatFixed(0.0006, 3, 'pt')).toBe('0,001');
    expect(formatFixed(0.00049, 3, 'en')).toBe('0.000');
  });

  it('writes what is not a finite number as a dash, and −0 as 0', () => {
    for (const value of [Number.NaN, Infinity, -Infinity]) {
      expect(formatFixed(value, 3, 'pt')).toBe('—');
      expect(formatCount(value, 'en')).toBe('—');
    }
    expect(formatFixed(-0, 2, 'en')).toBe('0.00');
  });

  it('groups counts as each language does', () => {
    expect(formatCount(100000, 'pt')).toBe('100.000');
    expect(formatCount(100000, 'en')).toBe('100,000');
    expect(formatCount(1000, 'pt')).toBe('1.000');
    expect(formatCount(999, 'en')).toBe('999');
    expect(formatCount(1234567, 'en')).toBe((1234567).toLocaleString('en-US'));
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
