/**
 * The driver's messages in the page's words. The messages are Chromium's (ANGLE on SwiftShader),
 * collected by compiling each broken shader below in the browser.
 */
import { describe, expect, it } from 'vitest';
import { ShaderError } from '../../../../src/gl/program';
import {
  explainCompilerMessage,
  glslType,
} from '../../../../src/slides/exercise/compiler-messages';
import { logProblems } from '../../../../src/slides/exercise/grader';

const BASE = `#version 300 es
precision highp float;
uniform vec4 u_rotation;
in vec3 a_position;
vec3 rotate(vec4 q, vec3 v) {
  vec3 t = 2.0 * cross(q.xyz, v);
  return v + q.w * t + cross(q.xyz, t);
}
void main() {
  gl_Position = vec4(rotate(u_rotation, a_position), 1.0);
}
`;

/** What Chromium's WebGL2 said for BASE broken as `edit` does. */
const REAL: { name: string; edit: (s: string) => string; log: string }[] = [
  {
    name: 'missing ; before a statement',
    edit: (s) => s.replace('cross(q.xyz, v);', 'cross(q.xyz, v)'),
    log: "ERROR: 0:7: 'return' : syntax error\n",
  },
  {
    name: 'missing ; before }',
    edit: (s) => s.replace('cross(q.xyz, t);', 'cross(q.xyz, t)'),
    log: "ERROR: 0:8: '}' : syntax error\n",
  },
  {
    name: 'undeclared identifier',
    edit: (s) => s.replace('q.w * t', 'q.w * s'),
    log: "ERROR: 0:7: 's' : undeclared identifier\n",
  },
  {
    name: 'a misspelt function',
    edit: (s) => s.replace('cross(q.xyz, t)', 'crosss(q.xyz, t)'),
    log: "ERROR: 0:7: 'crosss' : no matching overloaded function found\n",
  },
  {
    name: 'vec4 = vec3',
    edit: (s) => s.replace('vec3 t = 2.0 *', 'vec4 t = 2.0 *'),
    log: "ERROR: 0:6: '=' : dimension mismatch\nERROR: 0:6: '=' : cannot convert from 'highp 3-component vector of float' to 'highp 4-component vector of float'\nERROR: 0:7: '+' : wrong operand types - no operation '+' exists that takes a left-hand operand of type 'in highp 3-component vector of float' and a right operand of type 'highp 4-component vector of float' (or there is no acceptable conversion)\nERROR: 0:7: 'cross' : no matching overloaded function found\n",
  },
  {
    name: 'int times vec3',
    edit: (s) => s.replace('2.0 *', '2 *'),
    log: "ERROR: 0:6: '*' : wrong operand types - no operation '*' exists that takes a left-hand operand of type 'const int' and a right operand of type 'highp 3-component vector of float' (or there is no acceptable conversion)\nERROR: 0:6: '=' : cannot convert from 'const int' to 'highp 3-component vector of float'\n",
  },
  {
    name: 'wrong arguments',
    edit: (s) => s.replace('cross(q.xyz, v)', 'cross(q, v)'),
    log: "ERROR: 0:6: 'cross' : no matching overloaded function found\nERROR: 0:6: '=' : dimension mismatch\nERROR: 0:6: '=' : cannot convert from 'const mediump float' to 'highp 3-component vector of float'\n",
  },
  {
    name: 'a missing )',
    edit: (s) => s.replace('cross(q.xyz, v);', 'cross(q.xyz, v;'),
    log: "ERROR: 0:6: ';' : syntax error\n",
  },
  {
    name: 'a missing }',
    edit: (s) => s.replace('cross(q.xyz, t);\n}', 'cross(q.xyz, t);\n'),
    log: "ERROR: 0:9: '{' : syntax error\n",
  },
  {
    name: 'the end cut off',
    edit: (s) => s.slice(0, s.length - 4),
    log: "ERROR: 0:10: '' : syntax error\n",
  },
];

const problemsOf = (name: string) => {
  const real = REAL.find((r) => r.name === name);
  if (!real) throw new Error(name);
  const source = real.edit(BASE);
  expect(source).not.toBe(BASE);
  return logProblems(new ShaderError('exercise.vert', 'vertex', real.log, source, []), source);
};
const en = (problem: { text: unknown } | undefined) =>
  (problem?.text as { en: string } | undefined)?.en ?? '';

describe('the line a syntax error is shown at', () => {
  it('is the line missing its ;, not the next one the driver names', () => {
    const [problem] = problemsOf('missing ; before a statement');
    expect(problem).toMatchObject({ line: 6, driver: "ERROR: 0:7: 'return' : syntax error" });
    expect(en(problem)).toContain('‘;’ missing at the end of this line');
    expect(en(problem)).toContain('line 7');
    expect(problemsOf('missing ; before }')[0]?.line).toBe(7);
  });

  it('stays the driver’s when the line before ends a statement or a block, or the token is mid-line', () => {
    expect(problemsOf('a missing }')[0]?.line).toBe(9);
    const [paren] = problemsOf('a missing )');
    expect(paren?.line).toBe(6);
    expect(en(paren)).toContain('Syntax error at ‘;’');
    expect(en(problemsOf('the end cut off')[0])).toContain('closing ‘}’');
  });

  it('skips blank and comment lines, and stops at a directive', () => {
    const source = 'vec3 f() {\n  vec3 a = vec3(1.0)  // one\n\n  /* a\n  b */\n  return a;\n}';
    expect(explainCompilerMessage("'return' : syntax error", 6, source)?.line).toBe(2);
    expect(
      explainCompilerMessage("'precision' : syntax error", 2, '#version 300 es\nprecision')?.line,
    ).toBe(2);
  });
});

describe('the page’s words for the driver’s', () => {
  it('name an undeclared identifier and a function no overload of which fits', () => {
    expect(en(problemsOf('undeclared identifier')[0])).toBe(
      '‘s’ is not declared: is a declaration missing, or is the name spelt differently?',
    );
    expect(en(problemsOf('a misspelt function')[0])).toContain(
      'No function ‘crosss’ takes these arguments',
    );
    const [cross] = problemsOf('wrong arguments');
    expect(en(cross)).toContain('No function ‘cross’');
    expect(cross?.driver).toBe("ERROR: 0:6: 'cross' : no matching overloaded function found");
  });

  it('write a type mismatch with GLSL’s type names, and point out int against float', () => {
    const mismatch = problemsOf('vec4 = vec3').map(en);
    expect(mismatch[1]).toBe('Type mismatch: a vec3 cannot become a vec4 (at ‘=’).');
    expect(mismatch[2]).toBe('Type mismatch: ‘+’ does not apply to vec3 and vec4.');
    const int = problemsOf('int times vec3');
    expect(en(int[0])).toContain(
      '‘*’ does not apply to int and vec3. In GLSL ES, 2 is an int and 2.0 a float',
    );
    expect((int[0]?.text as { pt: string }).pt).toContain(
      '‘*’ não se aplica a int e vec3. Em GLSL ES, 2 é int',
    );
  });

  it('are in both languages for every message above', () => {
    for (const real of REAL)
      for (const problem of problemsOf(real.name)) {
        expect(problem.driver, real.name).toMatch(/^ERROR: 0:\d+: /);
        const text = problem.text as { pt: string; en: string };
        expect(text.pt.length, real.name).toBeGreaterThan(10);
        expect(text.en.length, real.name).toBeGreaterThan(10);
        expect(text.pt, real.name).not.toBe(text.en);
      }
  });

  it('leave an unknown message and the fragment shader’s as the driver wrote them', () => {
    const log = "ERROR: 0:3: 'x' : something new\n";
    expect(logProblems(new ShaderError('e', 'vertex', log, BASE, []), BASE)).toEqual([
      { line: 3, text: "'x' : something new" },
    ]);
    expect(
      logProblems(
        new ShaderError('e', 'fragment', "ERROR: 0:2: 'y' : syntax error", BASE, []),
        BASE,
      ),
    ).toEqual([{ line: 2, text: "(fragment shader) ERROR: 0:2: 'y' : syntax error" }]);
  });
});

describe('glslType', () => {
  it('writes ANGLE’s types as GLSL types', () => {
    expect(glslType('in highp 3-component vector of float')).toBe('vec3');
    expect(glslType('const mediump float')).toBe('float');
    expect(glslType('highp 4-component vector of int')).toBe('ivec4');
    expect(glslType('highp 4X4 matrix of float')).toBe('mat4');
    expect(glslType('highp 2X3 matrix of float')).toBe('mat2x3');
    expect(glslType('const int')).toBe('int');
  });
});
