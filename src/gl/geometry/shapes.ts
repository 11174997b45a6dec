/**
 * The other meshes of the lesson: a torus ring for gimbals, a sphere and a great-circle line, an
 * arrow, and the three axis arrows. Small on purpose (the SwiftShader budget is about 10k triangles
 * a frame at 800×600).
 */
import {
  AXIS_COLORS,
  cross,
  MeshBuilder,
  normalize,
  type Color,
  type Mesh,
  type Vec3,
} from './mesh';

/**
 * A torus in the XY plane (its axis is Z), for a gimbal ring: `radius` to the middle of the tube,
 * `tube` the tube's radius. 40 × 6 segments: 480 triangles.
 */
export function createTorus(
  radius: number,
  tube: number,
  color: Color,
  segments = 40,
  tubeSegments = 6,
): Mesh {
  const builder = new MeshBuilder();
  const point = (i: number, j: number): Vec3 => {
    const u = (2 * Math.PI * i) / segments;
    const v = (2 * Math.PI * j) / tubeSegments;
    const r = radius + tube * Math.cos(v);
    return [r * Math.cos(u), r * Math.sin(u), tube * Math.sin(v)];
  };
  for (let i = 0; i < segments; i++) {
    for (let j = 0; j < tubeSegments; j++) {
      builder.polygon([point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)], color);
    }
  }
  return builder.build();
}

/** A sphere of the given radius (latitude–longitude), 24 × 12 segments: 528 triangles. */
export function createSphere(radius: number, color: Color, segments = 24, rings = 12): Mesh {
  const builder = new MeshBuilder();
  const point = (i: number, j: number): Vec3 => {
    const longitude = (2 * Math.PI * i) / segments;
    const latitude = Math.PI * (j / rings - 0.5);
    return [
      radius * Math.cos(latitude) * Math.cos(longitude),
      radius * Math.cos(latitude) * Math.sin(longitude),
      radius * Math.sin(latitude),
    ];
  };
  for (let i = 0; i < segments; i++) {
    for (let j = 0; j < rings; j++) {
      const a = point(i, j),
        b = point(i + 1, j),
        c = point(i + 1, j + 1),
        d = point(i, j + 1);
      if (j === 0) builder.polygon([a, c, d], color);
      else if (j === rings - 1) builder.polygon([a, b, d], color);
      else builder.polygon([a, b, c, d], color);
    }
  }
  return builder.build();
}

/**
 * A great circle as line segments: the unit circle in the plane perpendicular to `normal`, scaled
 * by `radius`. Drawn with gl.LINES.
 */
export function createGreatCircle(normal: Vec3, radius: number, color: Color, segments = 96): Mesh {
  const n = normalize(normal);
  // Two unit vectors spanning the plane perpendicular to n.
  const helper: Vec3 = Math.abs(n[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
  const u = normalize(cross(n, helper));
  const v = cross(n, u);
  const builder = new MeshBuilder('lines');
  const point = (i: number): Vec3 => {
    const a = (2 * Math.PI * i) / segments;
    return [
      radius * (u[0] * Math.cos(a) + v[0] * Math.sin(a)),
      radius * (u[1] * Math.cos(a) + v[1] * Math.sin(a)),
      radius * (u[2] * Math.cos(a) + v[2] * Math.sin(a)),
    ];
  };
  for (let i = 0; i < segments; i++) builder.segment(point(i), point(i + 1), color);
  return builder.build();
}

/**
 * An arrow from the origin along +Z: a shaft of `length − headLength` and a cone head, 12 sides:
 * 60 triangles.
 */
export function createArrow(
  length: number,
  color: Color,
  {
    shaftRadius = 0.02 * length,
    headRadius = 0.06 * length,
    headLength = 0.22 * length,
    sides = 12,
  } = {},
): Mesh {
  const shaftEnd = length - headLength;
  return new MeshBuilder()
    .loft(
      [
        [0, 0, 0],
        [0, 0, shaftEnd],
        [0, 0, shaftEnd],
        [0, 0, length],
      ],
      [shaftRadius, shaftRadius, headRadius, 0],
      [1, 0, 0],
      [0, 1, 0],
      sides,
      () => color,
    )
    .build();
}

/** The three axis arrows from the origin: X red, Y green, Z blue. 180 triangles. */
export function createAxes(length = 1): Mesh {
  const builder = new MeshBuilder();
  // The Z arrow turned onto X (z→x, x→y, y→z) and onto Y (z→y, x→z, y→x).
  const toX = (v: Vec3): Vec3 => [v[2], v[0], v[1]];
  const toY = (v: Vec3): Vec3 => [v[1], v[2], v[0]];
  builder.append(createArrow(length, AXIS_COLORS[0]), (p, n) => [toX(p), toX(n)]);
  builder.append(createArrow(length, AXIS_COLORS[1]), (p, n) => [toY(p), toY(n)]);
  builder.append(createArrow(length, AXIS_COLORS[2]));
  return builder.build();
}

/**
 * The three coordinate axes as thin lines through the origin, from −length to +length, X red,
 * Y green, Z blue: a faint fixed reference beside solid arrows.
 */
export function createAxisLines(length = 1): Mesh {
  const lines = new MeshBuilder('lines');
  AXIS_COLORS.forEach((color, i) => {
    const end: Vec3 = [i === 0 ? length : 0, i === 1 ? length : 0, i === 2 ? length : 0];
    lines.segment([-end[0], -end[1], -end[2]], end, color);
  });
  return lines.build();
}
