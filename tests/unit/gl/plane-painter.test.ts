/** The complex plane's 2D strokes: geometry built on the CPU, with edge distances for smoothing. */
import { describe, expect, it } from 'vitest';
import { arcPoints, dashes, FLOATS_PER_VERTEX, PlanePainter } from '../../../src/gl/plane-painter';

const BLACK = [0, 0, 0, 1] as const;

/** The painter's vertices as records. */
function vertices(painter: PlanePainter) {
  const data = painter.vertices;
  const out = [];
  for (let i = 0; i < data.length; i += FLOATS_PER_VERTEX)
    out.push({
      x: data[i]!,
      y: data[i + 1]!,
      local: Math.hypot(data[i + 2]!, data[i + 3]!),
      radius: data[i + 4]!,
      alpha: data[i + 8]!,
    });
  return out;
}

describe('plane painter', () => {
  it('a segment is two triangles reaching one pixel past its half width', () => {
    // 100 CSS px a unit, 2 device px a CSS px: a 3 px stroke is 3 device px from its middle.
    const painter = new PlanePainter().begin(100, 2);
    painter.segment([0, 0], [1, 0], 3, BLACK);
    const v = vertices(painter);
    expect(v).toHaveLength(6);
    for (const vertex of v) {
      expect(vertex.radius).toBe(3);
      expect(vertex.local).toBe(4);
      // 4 device px = 2 CSS px = 0.02 units from the line.
      expect(Math.abs(vertex.y)).toBeCloseTo(0.02, 6);
    }
  });

  it('mitres the joins: the corner of a right angle is √2 farther out', () => {
    const painter = new PlanePainter().begin(100, 1);
    painter.stroke(
      [
        [0, 0],
        [1, 0],
        [1, 1],
      ],
      2,
      BLACK,
    );
    const corner = vertices(painter).filter((v) => Math.abs(v.x - 1) < 0.05 && v.y < 0.05);
    const distances = corner.map((v) => Math.hypot(v.x - 1, v.y));
    // Half width 1 + fringe 1 = 2 px = 0.02 units, times √2 at the mitre.
    expect(Math.max(...distances)).toBeCloseTo(0.02 * Math.SQRT2, 6);
  });

  it('a disc is one quad with its radius, and a fill covers fully', () => {
    const painter = new PlanePainter().begin(50, 1);
    painter.disc([1, 1], 6, BLACK);
    painter.fill(
      [
        [0, 0],
        [1, 0],
        [1, 1],
        [0, 1],
      ],
      BLACK,
    );
    const v = vertices(painter);
    expect(v).toHaveLength(6 + 6);
    expect(v.slice(0, 6).every((d) => d.radius === 6)).toBe(true);
    expect(v.slice(6).every((d) => d.radius > 1000 && d.local === 0)).toBe(true);
  });

  it('an arrow stops its tip short by the gap and keeps a head on short arrows', () => {
    const painter = new PlanePainter().begin(100, 1);
    painter.arrow([0, 0], [1, 0], 2, BLACK, 12, 10);
    const xs = vertices(painter).map((v) => v.x);
    // The tip is at 0.9 (10 px short of 1); only its mitred fringe reaches a few pixels past.
    expect(Math.max(...xs)).toBeGreaterThan(0.9);
    expect(Math.max(...xs)).toBeLessThan(0.9 + 0.045);
    const short = new PlanePainter().begin(100, 1);
    short.arrow([0, 0], [0.05, 0], 2, BLACK);
    expect(short.vertexCount).toBeGreaterThan(6);
  });

  it('skips what has no extent or is not finite, and grows its storage as needed', () => {
    const painter = new PlanePainter().begin(100, 1);
    painter.segment([0, 0], [0, 0], 2, BLACK);
    painter.arrow([1, 1], [1, 1], 2, BLACK);
    painter.segment([0, 0], [Number.NaN, 1], 2, BLACK);
    expect(painter.vertexCount).toBe(0);
    for (let i = 0; i < 1000; i++) painter.segment([0, i], [1, i], 1, BLACK);
    expect(painter.vertexCount).toBe(6000);
    expect(painter.vertices.every(Number.isFinite)).toBe(true);
    painter.begin(100, 1);
    expect(painter.vertexCount).toBe(0);
  });
});

describe('arcs and dashes', () => {
  it('arc points run from one angle to the other, ends included', () => {
    const points = arcPoints([0, 0], 2, 0, Math.PI / 2, 4);
    expect(points).toHaveLength(5);
    expect(points[0]![0]).toBeCloseTo(2, 12);
    expect(points[4]![1]).toBeCloseTo(2, 12);
  });

  it('dashes cut a line into pieces of the dash length, with gaps between', () => {
    // 10 px dashes, 5 px gaps, at 100 px a unit, along 0.5 units (50 px): 4 pieces (the last short).
    const pieces = dashes(
      [
        [0, 0],
        [0.5, 0],
      ],
      false,
      [10, 5],
      100,
    );
    expect(pieces.map((p) => [p[0]![0], p[p.length - 1]![0]])).toEqual(
      [
        [0, 0.1],
        [0.15, 0.25],
        [0.3, 0.4],
        [0.45, 0.5],
      ].map(([a, b]) => [expect.closeTo(a!, 9), expect.closeTo(b!, 9)]),
    );
  });
});
