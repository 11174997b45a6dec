import { describe, expect, it } from 'vitest';
import {
  ANGLE_LIMIT_RADIANS,
  formatAngle,
  formatCount,
  formatFixed,
  formatNumber,
  formatScientific,
  parseTypedAngle,
  parseTypedNumber,
  radiansToUnits,
  unitsToRadians,
} from '../../../../src/ui/format/format';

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

  it('tell a number too large for a double (∞) from text that is no number (NaN)', () => {
    expect(parseTypedNumber('9'.repeat(5000))).toBe(Infinity);
    expect(parseTypedNumber('-1e400')).toBe(-Infinity);
    expect(parseTypedNumber('1e308')).toBe(1e308);
  });
});

describe('typed angles', () => {
  it('read a number in the chosen units', () => {
    expect(parseTypedAngle('90', 'deg')).toBeCloseTo(Math.PI / 2, 15);
    expect(parseTypedAngle('−45,5', 'deg')).toBeCloseTo((-45.5 * Math.PI) / 180, 15);
    expect(parseTypedAngle('1,5', 'rad')).toBe(1.5);
    expect(Object.is(parseTypedAngle('-0', 'rad'), 0)).toBe(true);
  });

  it('read simple products and quotients of π as radians, in either units', () => {
    const cases: [string, number][] = [
      ['π', Math.PI],
      ['pi', Math.PI],
      ['PI', Math.PI],
      ['π/2', Math.PI / 2],
      ['3π/4', (3 * Math.PI) / 4],
      ['-pi/6', -Math.PI / 6],
      ['−π/6', -Math.PI / 6],
      ['2*pi', 2 * Math.PI],
      ['2 π', 2 * Math.PI],
      ['π*2', 2 * Math.PI],
      ['0,5π', 0.5 * Math.PI],
      ['0.25 pi / 2', Math.PI / 8],
      ['+π / 3', Math.PI / 3],
    ];
    for (const [text, radians] of cases)
      for (const units of ['rad', 'deg'] as const)
        expect(parseTypedAngle(text, units), `${text} (${units})`).toBeCloseTo(radians, 14);
  });

  it('refuse what is no angle (NaN) and what is beyond 1000 turns (±∞)', () => {
    for (const bad of ['', 'π/0', 'ππ', 'π/2/3', '2π3', 'p', 'pi2', '45°', 'x'])
      expect(parseTypedAngle(bad, 'rad'), bad).toBeNaN();
    expect(parseTypedAngle('360000', 'deg')).toBeCloseTo(ANGLE_LIMIT_RADIANS, 9);
    expect(parseTypedAngle('360001', 'deg')).toBe(Infinity);
    expect(parseTypedAngle('1e308', 'deg')).toBe(Infinity);
    expect(parseTypedAngle('-1e308', 'rad')).toBe(-Infinity);
    expect(parseTypedAngle('9'.repeat(5000), 'deg')).toBe(Infinity);
    expect(parseTypedAngle('2001π', 'rad')).toBe(Infinity);
    expect(parseTypedAngle('2000π', 'rad')).toBe(ANGLE_LIMIT_RADIANS);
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
            // Large magnitudes are written in scientific notation (tested below), not as Intl does.
            if (Math.abs(value) >= (grouping ? 1e15 : 1e6)) continue;
            expect(formatFixed(value, digits, language, grouping), `${value} to ${digits}`).toBe(
              intl(value, digits, language, grouping),
            );
            compared++;
          }
    expect(compared).toBeGreaterThan(values.length * 20);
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

  it('writes every large magnitude so, from a million up (grouped counts from 10¹⁵)', () => {
    expect(formatNumber(1e308, 3, 'pt')).toBe('1,000·10³⁰⁸');
    expect(formatNumber(-1e308, 4, 'en')).toBe('−1.0000·10³⁰⁸');
    expect(formatNumber(1234567, 1, 'en')).toBe('1.2·10⁶');
    expect(formatNumber(999999.4, 0, 'en')).toBe('999999');
    expect(formatNumber(-2.5e7, 0, 'pt')).toBe('−3·10⁷');
    expect(formatNumber(1e300, 12, 'en')).toBe('1.000000·10³⁰⁰');
    expect(formatCount(1234567, 'pt')).toBe('1.234.567');
    expect(formatCount(1e20, 'en')).toBe('1·10²⁰');
    expect(formatAngle(1e10, 'rad', 'pt')).toBe('1,000·10¹⁰ rad');
  });

  it('reads back what it writes, as the site writes it or typed with a caret', () => {
    for (const value of [1e308, -2.5e7, 1234567, 3.5e-4])
      for (const language of ['pt', 'en'] as const)
        for (const text of [formatNumber(value, 6, language), formatScientific(value, 6, language)])
          expect(parseTypedNumber(text), text).toBeCloseTo(value, -Math.log10(Math.abs(value)) + 5);
    expect(parseTypedNumber('1,5×10^-3')).toBe(1.5e-3);
    expect(parseTypedNumber('2 * 10^4')).toBe(2e4);
    for (const bad of ['1e3·10⁴', '·10⁴', '1·10', '1·10⁴x', '1·11⁴'])
      expect(parseTypedNumber(bad), bad).toBeNaN();
  });
});
