import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { errorLines, formatShaderError, resolveIncludes } from '../../../src/gl/program';

const shader = (name: string) =>
  readFileSync(resolve(import.meta.dirname, '../../../shaders', name), 'utf8');

/** GLSL ES 3.00 source rewritten in 1.00's words, to compare a shader with its WebGL1 twin. */
function as100(source: string, stage: 'vertex' | 'fragment'): string {
  let s = source.replace(/^#version 300 es\n/, '');
  if (stage === 'vertex') s = s.replace(/^in /gm, 'attribute ').replace(/^out /gm, 'varying ');
  else
    s = s
      .replace(/^in /gm, 'varying ')
      .replace(/^out vec4 outColor;\n\n?/m, '')
      .replace(/outColor/g, 'gl_FragColor');
  return body(s);
}

/** The code without comments and blank lines. */
function body(source: string): string {
  return source
    .split('\n')
    .map((line) => line.replace(/\/\/.*$/, '').trimEnd())
    .filter((line) => line.trim() !== '')
    .join('\n');
}

describe('shader sources', () => {
  it('quat.glsl defines quatRotate with the two-cross-product form and no #version line', () => {
    const chunk = shader('quat.glsl');
    expect(chunk).not.toMatch(/^\s*#version/m);
    expect(body(chunk)).toContain('vec3 quatRotate(vec4 q, vec3 v) {');
    expect(body(chunk)).toContain('vec3 t = 2.0 * cross(q.xyz, v);');
    expect(body(chunk)).toContain('return v + q.w * t + cross(q.xyz, t);');
  });

  it('the GLSL ES 1.00 twins say the same as the 3.00 shaders', () => {
    expect(body(shader('quat-rotate-100.vert'))).toBe(as100(shader('quat-rotate.vert'), 'vertex'));
    expect(body(shader('shade-100.frag'))).toBe(as100(shader('shade.frag'), 'fragment'));
  });

  it('quat-rotate.vert takes the rotation as uniform vec4 u_rotation and rotates by quatRotate', () => {
    const source = shader('quat-rotate.vert');
    expect(source.startsWith('#version 300 es\n')).toBe(true);
    expect(source).toMatch(/^uniform vec4 u_rotation;/m);
    expect(source).toMatch(/^in vec3 a_position;/m);
    expect(source).toContain('quatRotate(u_rotation, a_position');
  });
});

describe('includes', () => {
  it('paste the chunk where the #include line was, and refuse unknown names', () => {
    const out = resolveIncludes('a\n#include "x.glsl"\nb', { 'x.glsl': 'float x;\n' });
    expect(out).toBe('a\nfloat x;\nb');
    expect(() => resolveIncludes('#include "nope.glsl"', {})).toThrow(/nope\.glsl/);
    expect(resolveIncludes(shader('quat-rotate.vert'))).toContain(
      'vec3 quatRotate(vec4 q, vec3 v)',
    );
  });
});

describe('shader errors', () => {
  const source = [
    '#version 300 es',
    'precision highp float;',
    'void main() {',
    '  gl_Position = vec4(1.0) +;',
    '}',
  ].join('\n');
  const log = "ERROR: 0:4: ';' : syntax error\nERROR: 1 compilation errors.  No code generated.\n";

  it('find the lines a driver log points at', () => {
    expect(errorLines(log)).toEqual([4]);
    expect(errorLines('0(12) : error C0000: syntax error')).toEqual([12]);
    expect(errorLines('WARNING: 0:2: something\nERROR: 0:9: else')).toEqual([2, 9]);
  });

  it('keep messages that point past the end of the source', () => {
    const message = formatShaderError(
      'short.frag',
      'fragment',
      "ERROR: 0:9: '' : syntax error",
      'void main() {}',
    );
    expect(message).toContain("ERROR: 0:9: '' : syntax error");
  });

  it('name the shader, number the source and put the message under its line', () => {
    const message = formatShaderError('broken.vert', 'vertex', log, source);
    const lines = message.split('\n');
    expect(lines[0]).toBe('The vertex shader "broken.vert" failed to compile:');
    const marked = lines.findIndex((l) => l.startsWith('> 4 |'));
    expect(marked).toBeGreaterThan(0);
    expect(lines[marked]).toContain('gl_Position = vec4(1.0) +;');
    expect(lines[marked + 1]).toMatch(/^ +\^ ERROR: 0:4: ';' : syntax error$/);
    expect(message).toContain('  1 | #version 300 es');
    expect(message).toContain('ERROR: 1 compilation errors.');
  });
});
