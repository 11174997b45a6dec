import { describe, expect, it } from 'vitest';
import { OBJ_MAX_TRIANGLES, primitiveCount, type Mesh } from '../../../src/gl/geometry';
import { parseObj } from '../../../src/gl/geometry/obj';

const TETRAHEDRON = `# a tetrahedron
v 0 0 0
v 2 0 0
v 0 2 0
v 0 0 2
f 1 3 2
f 1 2 4
f 1 4 3
f 2 3 4
`;

function ok(text: string): { mesh: Mesh; triangles: number; vertices: number } {
  const result = parseObj(text);
  if (!result.ok) throw new Error(`refused: ${JSON.stringify(result.problem)}`);
  return result;
}

function problem(text: string, maxTriangles?: number) {
  const result = parseObj(text, maxTriangles);
  if (result.ok) throw new Error('accepted');
  return result.problem;
}

function point(mesh: Mesh, i: number, which: 'positions' | 'normals' | 'colors' = 'positions') {
  const a = mesh[which];
  return [a[3 * i]!, a[3 * i + 1]!, a[3 * i + 2]!];
}

describe('parseObj', () => {
  it('reads vertices and faces into flat triangles, centred and of bounding radius 1', () => {
    const { mesh, triangles, vertices } = ok(TETRAHEDRON);
    expect(triangles).toBe(4);
    expect(vertices).toBe(4);
    expect(primitiveCount(mesh)).toBe(4);
    expect(mesh.positions.length).toBe(4 * 3 * 3);
    // The box [0, 2]³ is centred at (1, 1, 1); the farthest corner, the origin, is √3 away.
    expect(point(mesh, 0)).toEqual(
      [-1, -1, -1].map((c) => Math.fround(c / Math.sqrt(3))).map((c) => expect.closeTo(c, 6)),
    );
    let farthest = 0;
    for (let i = 0; i < mesh.positions.length / 3; i++)
      farthest = Math.max(farthest, Math.hypot(...point(mesh, i)));
    expect(farthest).toBeCloseTo(1, 6);
  });

  it('gives each face its own outward normal and a colour from it', () => {
    const { mesh } = ok(TETRAHEDRON);
    // f 1 3 2 lies in z = 0, wound to face −z.
    expect(point(mesh, 0, 'normals')).toEqual([0, 0, -1]);
    const [r, g, b] = point(mesh, 0, 'colors');
    expect(b).toBeLessThan(r!);
    expect(r).toBeCloseTo(g!, 6);
  });

  it('triangulates polygons as fans from their first corner', () => {
    const { mesh, triangles } = ok('v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 0.5 0\nf 1 2 3 4 5\n');
    expect(triangles).toBe(3);
    // Triangles (1 2 3), (1 3 4), (1 4 5): each starts at vertex 1.
    const first = point(mesh, 0);
    expect(point(mesh, 3)).toEqual(first);
    expect(point(mesh, 6)).toEqual(first);
    // The fan's shared edges: (1 3) and (1 4).
    expect(point(mesh, 4)).toEqual(point(mesh, 2));
    expect(point(mesh, 7)).toEqual(point(mesh, 5));
  });

  it('reads every corner form and negative indices', () => {
    const forms = [
      'f 1 2 3',
      'f 1/1 2/2 3/3',
      'f 1//1 2//1 3//1',
      'f 1/1/1 2/2/1 3/3/1',
      'f -3 -2 -1',
      'f -3/-3/-1 -2/-2/-1 -1/-1/-1',
    ];
    const head = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n';
    const reference = ok(`${head}f 1 2 3\n`).mesh.positions;
    for (const form of forms) expect(ok(`${head}${form}\n`).mesh.positions).toEqual(reference);
  });

  it('counts negative indices back from the vertices read so far', () => {
    const { mesh } = ok('v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf -1 -2 -3\n');
    expect(primitiveCount(mesh)).toBe(2);
    // The second face uses the new vertex (5, 5, 5), the farthest one: at distance 1.
    expect(Math.hypot(...point(mesh, 3))).toBeCloseTo(1, 6);
  });

  it('takes the file’s normals for shading and its side, turning reversed faces over', () => {
    const { mesh } = ok('v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 -2\nf 1//1 2//1 3//1\n');
    // Wound toward +z, but the normals say −z: the triangle is turned to face −z.
    expect(point(mesh, 0, 'normals')).toEqual([0, 0, -1]);
    expect(point(mesh, 1)).toEqual(point(ok('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 3 2\n').mesh, 1));
  });

  it('uses vertex colours when the file has them', () => {
    const { mesh } = ok('v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 2\nf 1 2 3\n');
    expect(point(mesh, 0, 'colors')).toEqual([1, 0, 0]);
    expect(point(mesh, 2, 'colors')).toEqual([0, 0, 1]);
  });

  it('skips comments, blank lines, groups, materials and lines, and joins continued lines', () => {
    const text = [
      'mtllib model.mtl',
      'o thing  # a comment',
      '',
      'g part',
      's off',
      'usemtl red',
      'v 0 0 0\r',
      'v 1 0 0',
      'v 0 1 \\',
      '  0',
      'l 1 2',
      'f 1 2 3',
    ].join('\n');
    expect(ok(text).triangles).toBe(1);
  });

  describe('refuses, naming the line', () => {
    it('a line that is not OBJ', () => {
      expect(problem('v 0 0 0\nhello world\n')).toEqual({
        kind: 'statement',
        line: 2,
        text: 'hello world',
      });
      // Binary junk is quoted without its control characters.
      expect(problem('\u0000\u0001PNG\u001a')).toMatchObject({ kind: 'statement', line: 1 });
      expect(problem('\u0000\u0001PNG\u001a')).toHaveProperty('text', 'PNG');
    });

    it('vertices with missing, extra or bad numbers', () => {
      expect(problem('v 1 2\n')).toEqual({ kind: 'numbers', line: 1, text: 'v 1 2' });
      expect(problem('\n\nv 1 2 abc\n')).toMatchObject({ kind: 'numbers', line: 3 });
      expect(problem('v 1 2 3 4 5\n')).toMatchObject({ kind: 'numbers', line: 1 });
      expect(problem('v 1 2 1e999\n')).toMatchObject({ kind: 'numbers', line: 1 });
      expect(problem('v 1 2 3\nvn 0 1\n')).toMatchObject({ kind: 'numbers', line: 2 });
      expect(problem('v 1,5 2 3\n')).toMatchObject({ kind: 'numbers', line: 1 });
    });

    it('faces with too few corners, bad corners or indices that point nowhere', () => {
      const head = 'v 0 0 0\nv 1 0 0\nv 0 1 0\n';
      expect(problem(`${head}f 1 2\n`)).toMatchObject({ kind: 'face', line: 4 });
      expect(problem(`${head}f 1 2 x\n`)).toEqual({ kind: 'corner', line: 4, text: 'x' });
      expect(problem(`${head}f 1 2 3/\n`)).toMatchObject({ kind: 'corner', line: 4 });
      expect(problem(`${head}f 1 2 1.5\n`)).toMatchObject({ kind: 'corner', line: 4 });
      expect(problem(`${head}f 1 2 4\n`)).toEqual({
        kind: 'index',
        line: 4,
        index: 4,
        what: 'v',
        count: 3,
      });
      expect(problem(`${head}f 0 1 2\n`)).toMatchObject({ kind: 'index', index: 0 });
      expect(problem(`${head}f -4 1 2\n`)).toMatchObject({ kind: 'index', index: -4 });
      expect(problem(`${head}f 1//1 2//1 3//1\n`)).toMatchObject({ kind: 'index', what: 'vn' });
      expect(problem(`${head}f 1/1 2/1 3/1\n`)).toMatchObject({ kind: 'index', what: 'vt' });
      // An index to a vertex that comes later is not allowed either.
      expect(problem('v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n')).toMatchObject({
        kind: 'index',
        line: 3,
      });
    });

    it('more triangles than the limit, at the line that passes it', () => {
      const head = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n';
      expect(problem(`${head}f 1 2 3\nf 1 2 3 4\n`, 2)).toEqual({
        kind: 'triangles',
        line: 6,
        limit: 2,
      });
      expect(OBJ_MAX_TRIANGLES).toBe(200_000);
    });

    it('a file with no faces, or with no size', () => {
      expect(problem('# nothing\nv 0 0 0\n')).toEqual({ kind: 'empty' });
      expect(problem('')).toEqual({ kind: 'empty' });
      expect(problem('v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n')).toEqual({ kind: 'extent' });
      expect(problem('v -1e308 0 0\nv 1e308 0 0\nv 0 1 0\nf 1 2 3\n')).toEqual({
        kind: 'extent',
      });
    });
  });
});
