import { describe, expect, it } from 'vitest';
import {
  checkSource,
  forLoopIterations,
  glslVersion,
  loopProblems,
  MAX_SOURCE_BYTES,
  sizeProblem,
  stripComments,
} from '../../../../src/slides/exercise/glsl-check';
import { starterSource } from '../../../../src/slides/exercise/sources';

const lines = (source: string) => loopProblems(source).map((p) => p.line);

describe('the size check', () => {
  it('takes sources up to 20 KB of UTF-8 and refuses one byte more', () => {
    expect(sizeProblem('a'.repeat(MAX_SOURCE_BYTES))).toBeNull();
    expect(sizeProblem('a'.repeat(MAX_SOURCE_BYTES + 1))?.message.en).toContain('20.0 KB');
    // Bytes, not characters: "é" is two bytes.
    expect(sizeProblem('é'.repeat(MAX_SOURCE_BYTES / 2 + 1))).not.toBeNull();
  });

  it('is the only problem reported for an oversize source', () => {
    const huge = `${'while (true) {}\n'.repeat(2000)}`;
    expect(checkSource(huge).problems).toHaveLength(1);
  });
});

describe('the version', () => {
  it('tells GLSL ES 3.00 from 1.00 by #version, none meaning 1.00', () => {
    expect(glslVersion('#version 300 es\nvoid main() {}')).toBe('300 es');
    expect(glslVersion('  #  version   300   es\n')).toBe('300 es');
    expect(glslVersion('#version 100\n')).toBe('100');
    expect(glslVersion('void main() {}')).toBe('100');
    expect(glslVersion('// #version 300 es\nvoid main() {}')).toBe('100');
  });

  it('refuses another version at its line', () => {
    const problem = glslVersion('// desktop\n#version 330 core\n');
    expect(typeof problem).toBe('object');
    expect(problem).toMatchObject({ line: 2 });
  });
});

describe('the loop check', () => {
  it('keeps line numbers when comments are stripped', () => {
    const code = stripComments('a /* x\ny */ b // while\nc');
    expect(code.split('\n')).toHaveLength(3);
    expect(code).not.toContain('while');
  });

  it('refuses while and do … while at their lines, but not in comments', () => {
    expect(lines('void main() {\n  while (true) {}\n}')).toEqual([2]);
    expect(lines('void main() {\n  do {\n  } while (false);\n}')).toEqual([2]);
    expect(lines('// while\n/* do */ void main() {}')).toEqual([]);
    expect(lines('float dot_while = 1.0; float done = 2.0;')).toEqual([]);
  });

  it('counts plain for loops', () => {
    expect(forLoopIterations('int i = 0; i < 8; i++')).toBe(8);
    expect(forLoopIterations('int i = 0; i <= 8; ++i')).toBe(9);
    expect(forLoopIterations('int i = 10; i > 0; i -= 3')).toBe(4);
    expect(forLoopIterations('float t = 0.0; t < 1.0; t += 0.25')).toBe(4);
    expect(forLoopIterations('int i = 5; i < 0; i++')).toBe(0);
  });

  it('refuses for loops it cannot bound', () => {
    for (const header of [
      ';;',
      'int i = 0; i < n; i++',
      'int i = 0; i > 8; i++',
      'int i = 0; i < 8; j++',
      'int i = 0; i != 7; i += 2',
      'int i = 0; i < 8; i *= 2',
    ])
      expect(forLoopIterations(header), header).toBeNull();
    expect(lines('void main() {\n for (;;) {}\n}')).toEqual([2]);
    expect(lines('#define N 100000\nvoid main() { for (int i = 0; i < N; i++) {} }')).toEqual([2]);
  });

  it('refuses a counter changed in the body, loops too long, nesting too deep, and ##', () => {
    expect(lines('void main() { for (int i = 0; i < 8; i++) { i = 0; } }')).toEqual([1]);
    expect(lines('void main() { for (int i = 0; i < 8; i++) { int j = i; } }')).toEqual([]);
    expect(lines('void main() {\nfor (int i = 0; i < 5000; i++) {}\n}')).toEqual([2]);
    const nested = 'for (int i = 0; i < 1000; i++)\nfor (int j = 0; j < 1000; j++) {}';
    expect(lines(nested)).toEqual([2]);
    expect(lines('#define F(a) a##1\n')).toEqual([1]);
  });

  it('passes the starter and bounded loops', () => {
    expect(checkSource(starterSource('pt'))).toEqual({ version: '300 es', problems: [] });
    expect(
      checkSource('void main() { for (int k = 0; k < 3; k++) { gl_Position[k] = 0.0; } }').problems,
    ).toEqual([]);
  });
});
