import { describe, expect, it } from 'vitest';
// @ts-expect-error: a plain Node script without types
import { staticImports } from '../../../bench/page-weight.mjs';

describe('staticImports (the page-weight bench follows the built chunks)', () => {
  it('finds the static imports Rolldown writes, after a comment too, and not the dynamic ones', () => {
    const source =
      'import{n as e}from"../shell-B2.js";/* empty css */import{t}from"./demo-D.js";' +
      'import"./side-effect.js";export{a as b}from"./re-export.js";' +
      'const m=()=>import("./lazy-obj.js");x.import("./not-a-module.js")';
    expect(staticImports(source)).toEqual([
      '../shell-B2.js',
      './demo-D.js',
      './side-effect.js',
      './re-export.js',
    ]);
  });

  it('leaves bare and absolute specifiers alone (the build inlines packages)', () => {
    expect(staticImports('import{a}from"gl-matrix";import"/abs.js";')).toEqual([]);
  });
});
