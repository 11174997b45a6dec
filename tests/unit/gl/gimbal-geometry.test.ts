import { describe, expect, it } from 'vitest';
import {
  createAirplane,
  createGimbalRing,
  createGimbalStand,
  createTraceCircle,
  primitiveCount,
  type Mesh,
} from '../../../src/gl/geometry';

const RED: [number, number, number] = [1, 0, 0];

function positions(mesh: Mesh): [number, number, number][] {
  const out: [number, number, number][] = [];
  for (let i = 0; i < mesh.positions.length; i += 3)
    out.push([mesh.positions[i]!, mesh.positions[i + 1]!, mesh.positions[i + 2]!]);
  return out;
}

function expectWellFormed(mesh: Mesh): void {
  const count = mesh.positions.length / 3;
  for (const index of mesh.indices) expect(index).toBeLessThan(count);
  for (let i = 0; i < mesh.normals.length; i += 3) {
    const n = [mesh.normals[i]!, mesh.normals[i + 1]!, mesh.normals[i + 2]!];
    expect(Math.hypot(...n)).toBeCloseTo(1, 5);
  }
}

describe('gimbal meshes', () => {
  it('a ring is a torus in its XY plane with pins along ±X out to the ring around it', () => {
    const ring = createGimbalRing(1.5, 0.05, RED, 1.75);
    expectWellFormed(ring);
    expect(primitiveCount(ring)).toBeLessThanOrEqual(430);
    const points = positions(ring);
    const reach = Math.max(...points.map((p) => Math.abs(p[0])));
    expect(reach).toBeCloseTo(1.75, 5);
    // Nothing but the pins leaves the torus's band around radius 1.5.
    for (const [x, y, z] of points) {
      const onPin = Math.abs(y) < 0.03 && Math.abs(z) < 0.03;
      if (!onPin) expect(Math.abs(Math.hypot(x, y) - 1.5)).toBeLessThanOrEqual(0.0501);
    }
  });

  it('the stand reaches from the outer ring along ±X', () => {
    const stand = createGimbalStand(2.1, 2.3, RED);
    expectWellFormed(stand);
    const xs = positions(stand).map((p) => Math.abs(p[0]));
    expect(Math.min(...xs)).toBeCloseTo(2.1, 5);
    expect(Math.max(...xs)).toBeGreaterThan(2.3);
  });

  it('a trace circle is a thin tube around its radius, dashed with half the pieces', () => {
    const solid = createTraceCircle(2, 0.02, RED);
    const dashed = createTraceCircle(2, 0.02, RED, { dashed: true });
    expectWellFormed(solid);
    expectWellFormed(dashed);
    expect(primitiveCount(solid)).toBe(64 * 4 * 2);
    // 32 dashes, each 4 quads and two square caps.
    expect(primitiveCount(dashed)).toBe(32 * (4 * 2 + 2 * 2));
    for (const [x, y, z] of positions(solid)) {
      expect(Math.hypot(Math.hypot(x, y) - 2, z)).toBeCloseTo(0.02, 6);
    }
  });

  it('the whole rig stays within the frame budget (under 4000 triangles)', () => {
    const rings = [2.05, 1.75, 1.45].map((r) => createGimbalRing(r, 0.055, RED, r + 0.3));
    const halos = rings.slice(0, 2);
    const total = [
      ...rings,
      ...halos,
      createGimbalStand(2.1, 2.3, RED),
      createAirplane(),
      createTraceCircle(1, 0.02, RED),
      createTraceCircle(1, 0.03, RED, { dashed: true }),
    ].reduce((sum, mesh) => sum + primitiveCount(mesh), 0);
    expect(total).toBeLessThan(4000);
  });
});
