import { describe, expect, it } from 'vitest';
import { formatQuaternion, formatVector } from '../../../../src/ui/format/quaternion-text';

describe('quaternions as text', () => {
  it('are written scalar first, with the reader’s decimal mark and true minus signs', () => {
    const q = [1, -2, 0.25, 0.5];
    expect(formatQuaternion(q, 3, 'en')).toBe('0.500 + 1.000i − 2.000j + 0.250k');
    expect(formatQuaternion(q, 2, 'pt')).toBe('0,50 + 1,00i − 2,00j + 0,25k');
    expect(formatQuaternion([0, 0, 0, -1], 1, 'en')).toBe('−1.0 + 0.0i + 0.0j + 0.0k');
  });

  it('vectors separate components with semicolons where the comma is the decimal mark', () => {
    expect(formatVector([1, -2, 0.25], 2, 'en')).toBe('(1.00, −2.00, 0.25)');
    expect(formatVector([1, -2, 0.25], 2, 'pt')).toBe('(1,00; −2,00; 0,25)');
  });
});
