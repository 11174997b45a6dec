/** The vertex shader of the complex-rotation slide: c = a + bi as u_rotor, (x·a − y·b, x·b + y·a). */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { complexMultiply } from '../../../src/math';

const source = readFileSync(
  resolve(import.meta.dirname, '../../../shaders/complex-rotate.vert'),
  'utf8',
);

describe('complex-rotate.vert', () => {
  it('is GLSL ES 3.00 taking the complex number as uniform vec2 u_rotor', () => {
    expect(source.startsWith('#version 300 es\n')).toBe(true);
    expect(source).toMatch(/^uniform vec2 u_rotor;/m);
    expect(source).toMatch(/^in vec3 a_position;/m);
    expect(source).toContain('complexMultiply(a_position.xy, u_rotor)');
  });

  it('multiplies as the TypeScript complexMultiply does: (x·a − y·b, x·b + y·a)', () => {
    const body = /vec2 complexMultiply\(vec2 z, vec2 w\) \{\s*return vec2\(([^;]*)\);/.exec(source);
    expect(body?.[1]).toBe('z.x * w.x - z.y * w.y, z.x * w.y + z.y * w.x');
    // The same expression, evaluated, against the math module, for z = x + yi and w = a + bi.
    const [re, im] = (body?.[1] ?? '').split(', ');
    const evaluate = (expression: string, z: number[], w: number[]) =>
      Number(
        new Function(
          'z',
          'w',
          `return ${expression.replace(/\.x/g, '[0]').replace(/\.y/g, '[1]')};`,
        )(z, w),
      );
    for (const [z, w] of [
      [
        [0.74, 1.05],
        [0, 1],
      ],
      [
        [1.5, -0.5],
        [0.866, 0.5],
      ],
    ] as const) {
      const expected = complexMultiply([0, 0], w, z);
      expect(evaluate(re!, [...z], [...w])).toBeCloseTo(expected[0] as number, 12);
      expect(evaluate(im!, [...z], [...w])).toBeCloseTo(expected[1] as number, 12);
    }
  });
});
