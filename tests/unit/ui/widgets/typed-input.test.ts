import { describe, expect, it } from 'vitest';
import { parseTypedAngle, parseTypedNumber } from '../../../../src/ui/format/format';
import {
  angleRefusal,
  NUMBER_TOO_LARGE,
  numberRefusal,
} from '../../../../src/ui/widgets/typed-input';

const NOT_A_NUMBER = { pt: 'Digite um número.', en: 'Type a number.' };

describe('the one rule for typed numbers and angles', () => {
  it('says a number is too large, not missing, when a double cannot hold it', () => {
    expect(numberRefusal(parseTypedNumber('9'.repeat(5000)), NOT_A_NUMBER)).toBe(NUMBER_TOO_LARGE);
    expect(numberRefusal(parseTypedNumber('-1e400'), NOT_A_NUMBER)).toBe(NUMBER_TOO_LARGE);
    expect(numberRefusal(parseTypedNumber('1,2,3'), NOT_A_NUMBER)).toBe(NOT_A_NUMBER);
  });

  it('gives an example of an angle in the units the field is in', () => {
    const inDegrees = angleRefusal(parseTypedAngle('abc', 'deg'), 'deg');
    expect(inDegrees.en).toBe('Type an angle in degrees, such as 45 or −12.5.');
    expect(inDegrees.pt).toBe('Digite um ângulo em graus, como 45 ou −12,5.');
    const inRadians = angleRefusal(parseTypedAngle('π/2!', 'rad'), 'rad');
    expect(inRadians.en).toBe('Type an angle in radians, such as π/2, −π/6 or 1.2.');
    expect(inRadians.pt).toBe('Digite um ângulo em radianos, como π/2, −π/6 ou 1,2.');
    // The radian example is itself an angle the field takes.
    for (const example of ['π/2', '−π/6', '1,2'])
      expect(parseTypedAngle(example, 'rad')).not.toBeNaN();
  });

  it('says an angle beyond 1000 turns is too large, with the limit in the field’s units', () => {
    expect(angleRefusal(parseTypedAngle('1e308', 'deg'), 'deg')).toEqual({
      pt: 'Ângulo grande demais: use no máximo mil voltas (±360.000°).',
      en: 'That angle is too large: at most a thousand turns (±360,000°).',
    });
    expect(angleRefusal(parseTypedAngle('-1e308', 'rad'), 'rad').en).toBe(
      'That angle is too large: at most a thousand turns (±2000π rad).',
    );
  });
});
