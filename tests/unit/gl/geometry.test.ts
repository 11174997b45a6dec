import { describe, expect, it } from 'vitest';
import {
  AXIS_COLORS,
  createAirplane,
  createArrow,
  createAxes,
  createCube,
  createGreatCircle,
  createSphere,
  createTorus,
  createTube,
  createWireSphere,
  primitiveCount,
  type Mesh,
} from '../../../src/gl/geometry';

const RED: [number, number, number] = [1, 0, 0];

function vertex(mesh: Mesh, i: number, which: 'positions' | 'normals' | 'colors' = 'positions') {
  const a = mesh[which];
  return [a[3 * i]!, a[3 * i + 1]!, a[3 * i + 2]!] as const;
}

/** For each triangle: does its normal point away from `centreOf(triangle centroid)`? */
function outwardFraction(
  mesh: Mesh,
  centreOf: (p: readonly number[]) => readonly number[],
): number {
  let outward = 0;
  const triangles = primitiveCount(mesh);
  for (let t = 0; t < triangles; t++) {
    const [i, j, k] = [mesh.indices[3 * t]!, mesh.indices[3 * t + 1]!, mesh.indices[3 * t + 2]!];
    const a = vertex(mesh, i),
      b = vertex(mesh, j),
      c = vertex(mesh, k);
    const centroid = [0, 1, 2].map((d) => (a[d]! + b[d]! + c[d]!) / 3);
    const centre = centreOf(centroid);
    // The winding's normal, and the stored one.
    const e1 = [0, 1, 2].map((d) => b[d]! - a[d]!),
      e2 = [0, 1, 2].map((d) => c[d]! - a[d]!);
    const wound = [
      e1[1]! * e2[2]! - e1[2]! * e2[1]!,
      e1[2]! * e2[0]! - e1[0]! * e2[2]!,
      e1[0]! * e2[1]! - e1[1]! * e2[0]!,
    ];
    const stored = vertex(mesh, i, 'normals');
    const away = [0, 1, 2].map((d) => centroid[d]! - centre[d]!);
    const dot = (u: readonly number[], v: readonly number[]) =>
      u[0]! * v[0]! + u[1]! * v[1]! + u[2]! * v[2]!;
    if (dot(wound, away) > 0 && dot(stored, away) > 0 && dot(wound, stored) > 0) outward++;
  }
  return outward / triangles;
}

function checkWellFormed(mesh: Mesh) {
  const vertices = mesh.positions.length / 3;
  expect(mesh.normals.length).toBe(mesh.positions.length);
  expect(mesh.colors.length).toBe(mesh.positions.length);
  for (const index of mesh.indices) expect(index).toBeLessThan(vertices);
  for (let i = 0; i < vertices; i++) {
    expect(Math.hypot(...vertex(mesh, i, 'normals'))).toBeCloseTo(1, 5);
    for (const c of vertex(mesh, i, 'colors')) expect(c >= 0 && c <= 1).toBe(true);
  }
  expect(Array.from(mesh.positions).every(Number.isFinite)).toBe(true);
}

describe('meshes', () => {
  const meshes: [string, Mesh, number][] = [
    ['cube', createCube(), 300],
    ['torus', createTorus(1, 0.05, RED), 1000],
    ['sphere', createSphere(1, RED), 800],
    ['arrow', createArrow(1, RED), 100],
    ['axes', createAxes(), 300],
    ['airplane', createAirplane(), 2000],
  ];

  it.each(meshes)('%s is well formed and within its triangle budget', (_, mesh, budget) => {
    checkWellFormed(mesh);
    expect(primitiveCount(mesh)).toBeLessThanOrEqual(budget);
    expect(primitiveCount(mesh)).toBeGreaterThan(0);
  });

  it('the cube’s faces and the sphere’s wind outward', () => {
    expect(outwardFraction(createCube(), () => [0, 0, 0])).toBe(1);
    expect(outwardFraction(createSphere(1, RED), () => [0, 0, 0])).toBe(1);
  });

  it('the torus winds away from its tube’s core circle', () => {
    const core = (p: readonly number[]) => {
      const r = Math.hypot(p[0]!, p[1]!);
      return [p[0]! / r, p[1]! / r, 0];
    };
    expect(outwardFraction(createTorus(1, 0.1, RED), core)).toBe(1);
  });

  it('the arrow’s sides face away from its axis and its flat faces (tail, head’s base) face back', () => {
    const arrow = createArrow(1, RED);
    for (let t = 0; t < primitiveCount(arrow); t++) {
      const i = arrow.indices[3 * t]!;
      const n = vertex(arrow, i, 'normals');
      const centroid = [0, 1, 2].map(
        (d) =>
          [0, 1, 2].reduce((sum, k) => sum + vertex(arrow, arrow.indices[3 * t + k]!)[d]!, 0) / 3,
      );
      if (Math.abs(n[2]!) > 0.999) expect(n[2]).toBeLessThan(0);
      else expect(n[0]! * centroid[0]! + n[1]! * centroid[1]!).toBeGreaterThan(0);
    }
  });

  it('the cube is tinted by axis: +X reddish, +Y greenish, +Z bluish', () => {
    const cube = createCube();
    const colourFacing = (axis: number) => {
      for (let i = 0; i < cube.positions.length / 3; i++) {
        const n = vertex(cube, i, 'normals');
        if (n[axis]! > 0.99 && Math.abs(vertex(cube, i)[axis]! - 0.5) < 1e-6)
          return vertex(cube, i, 'colors');
      }
      throw new Error('no face');
    };
    for (const axis of [0, 1, 2]) {
      const colour = colourFacing(axis);
      const dominant = colour.indexOf(Math.max(...colour));
      expect(dominant).toBe(AXIS_COLORS[axis]!.indexOf(Math.max(...AXIS_COLORS[axis]!)));
    }
  });

  it('the axes point X red, Y green, Z blue', () => {
    const axes = createAxes(1);
    for (let i = 0; i < axes.positions.length / 3; i++) {
      const p = vertex(axes, i);
      const far = p.findIndex((c) => c > 0.9);
      if (far >= 0)
        expect(vertex(axes, i, 'colors')).toEqual(Array.from(new Float32Array(AXIS_COLORS[far]!)));
    }
  });

  it('the airplane has its nose at +X, its fin up (+Z) and its red light on the left (+Y)', () => {
    const plane = createAirplane();
    let nose = 0,
      top = 0;
    let redY = 0,
      greenY = 0;
    for (let i = 0; i < plane.positions.length / 3; i++) {
      const [x, y, z] = vertex(plane, i);
      const [r, g] = vertex(plane, i, 'colors');
      if (x > vertex(plane, nose)[0]) nose = i;
      if (z > vertex(plane, top)[2]) top = i;
      if (r! > 0.85 && g! < 0.15) redY = Math.max(redY, y);
      if (g! > 0.7 && r! < 0.15) greenY = Math.min(greenY, y);
    }
    expect(vertex(plane, nose)[0]).toBeCloseTo(1.2, 5);
    expect(vertex(plane, top)[0]).toBeLessThan(-0.9); // the fin is at the tail
    expect(vertex(plane, top)[2]).toBeCloseTo(0.5, 5);
    expect(redY).toBeGreaterThan(1);
    expect(greenY).toBeLessThan(-1);
  });

  it('a great circle is a closed loop of segments on the sphere, perpendicular to its normal', () => {
    const circle = createGreatCircle([1, 1, 0], 2, RED, 64);
    expect(circle.mode).toBe('lines');
    expect(primitiveCount(circle)).toBe(64);
    for (let i = 0; i < circle.positions.length / 3; i++) {
      const [x, y, z] = vertex(circle, i);
      expect(Math.hypot(x, y, z)).toBeCloseTo(2, 5);
      expect((x + y) / Math.SQRT2).toBeCloseTo(0, 5);
    }
  });
});

describe('createTube', () => {
  it('rings a polyline with 2·sides triangles a segment, all around the path', () => {
    const points: [number, number, number][] = Array.from({ length: 11 }, (_, k) => {
      const a = (k / 10) * Math.PI;
      return [Math.cos(a), Math.sin(a), 0];
    });
    const mesh = createTube(points.flat(), 0.05, RED, 8);
    // 10 segments × 8 quads × 2 triangles.
    expect(primitiveCount(mesh)).toBe(10 * 8 * 2);
    for (let i = 0; i < mesh.positions.length / 3; i++) {
      const [x, y, z] = vertex(mesh, i);
      // Every vertex is a tube radius away from the unit circle the path follows.
      expect(Math.hypot(Math.hypot(x, y) - 1, z)).toBeCloseTo(0.05, 2);
    }
  });

  it('gives an empty mesh for fewer than two distinct points', () => {
    expect(primitiveCount(createTube([1, 2, 3], 0.1, RED))).toBe(0);
    expect(primitiveCount(createTube([1, 2, 3, 1, 2, 3], 0.1, RED))).toBe(0);
  });
});

describe('createWireSphere', () => {
  it('draws meridians and parallels as segments on the sphere', () => {
    const mesh = createWireSphere(2, RED, 12, 5, 48);
    expect(mesh.mode).toBe('lines');
    expect(primitiveCount(mesh)).toBe(12 * 24 + 5 * 48);
    for (let i = 0; i < mesh.positions.length / 3; i++)
      expect(Math.hypot(...vertex(mesh, i))).toBeCloseTo(2, 5);
  });
});
