/** The complex-number field of the URL state (`a,b` for a + bi), used by the complex-plane slides. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { angle, complex, defineState, number, settle } from '../../../../src/ui/demo/url-state';

const state = defineState({
  z: complex({ default: [1.5, 0.5], min: -3, max: 3, step: 0.0001 }),
  free: complex({ default: [0, 0] }),
});

describe('complex field', () => {
  it('reads a,b and writes the short canonical form', () => {
    const { values, notices } = state.parse('?z=2,-1.25&free=1e3,-0');
    expect(values.z).toEqual([2, -1.25]);
    expect(values.free).toEqual([1000, 0]);
    expect(notices).toEqual([]);
    expect(state.serialize({ z: [2, -1.25], free: [0.1, 0] })).toBe('z=2,-1.25&free=0.1,0');
    expect(state.serialize({ z: [1.5, 0.5] })).toBe('');
    expect(state.serialize({ z: [1 / 3, 0.123456] })).toBe('z=0.3333,0.1235');
  });

  it('clamps each part to the range and says so', () => {
    const { values, notices } = state.parse('z=12.5,-4');
    expect(values.z).toEqual([3, -3]);
    expect(notices[0]?.kind).toBe('clamped');
    expect(notices[0]?.message.pt).toContain('3,-3');
  });

  it('refuses anything but two numbers, keeping the default', () => {
    for (const raw of ['1', '1,2,3', 'a,b', '1;2', '', 'NaN,0', 'Infinity,1', '1,,2']) {
      const { values, notices } = state.parse(`z=${encodeURIComponent(raw)}`);
      expect(values.z).toEqual([1.5, 0.5]);
      expect(notices[0]?.kind).toBe('invalid');
      expect(notices[0]?.message.en).toContain('two comma-separated numbers');
    }
  });

  it('writes invalid values as the default, never NaN', () => {
    expect(state.serialize({ z: [Number.NaN, 1] as unknown as [number, number] })).toBe('');
    expect(state.serialize({ z: [9, 1] })).toBe('');
  });

  it('round-trips: parse(serialize(v)) is v rounded to the step', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        (a, b) => {
          const once = state.parse(state.serialize({ z: [a, b] })).values.z;
          expect(Math.abs(once[0] - a)).toBeLessThanOrEqual(5e-5 + 1e-12);
          expect(Math.abs(once[1] - b)).toBeLessThanOrEqual(5e-5 + 1e-12);
          expect(state.parse(state.serialize({ z: once })).values.z).toEqual(once);
        },
      ),
    );
  });
});

describe('settle', () => {
  it('gives the value a link reopens: an angle through 4-decimal degrees, a number through its step', () => {
    const phi = angle({ default: 0 });
    const once = settle(phi, 0.123456789);
    expect(phi.decode(phi.encode(once), 'phi')).toEqual({ ok: true, value: once });
    expect(Math.abs(once - 0.123456789)).toBeLessThan((0.00005 * Math.PI) / 180 + 1e-15);
    const r = number({ default: 1, min: 0, max: 2, step: 0.01 });
    expect(settle(r, 1.23456)).toBe(1.23);
    expect(settle(r, 5)).toBe(1); // invalid for the field: written as the default
  });
});
