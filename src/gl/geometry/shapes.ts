/**
 * The other meshes of the lesson: a torus ring for gimbals, a sphere and a great-circle line, an
 * arrow, and the three axis arrows. Small on purpose (the SwiftShader budget is about 10k triangles
 * a frame at 800×600).
 */
import {
  add,
  AXIS_COLORS,
  cross,
  MeshBuilder,
  normalize,
  scale,
  sub,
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

/** The world's axes as thin lines through the origin, from −length to +length, X red, Y green, Z blue. */
export function createAxisLines(length: number): Mesh {
  const lines = new MeshBuilder('lines');
  AXIS_COLORS.forEach((color, i) => {
    const end: Vec3 = [i === 0 ? length : 0, i === 1 ? length : 0, i === 2 ? length : 0];
    lines.segment([-end[0], -end[1], -end[2]], end, color);
  });
  return lines.build();
}

/**
 * A tube of `radius` along a polyline (an arc on a sphere, a path): a ring of `sides` corners at
 * every point, each ring's frame carried from the last by parallel transport so the tube does not
 * twist; open ends are capped. 2·sides triangles a segment. Fewer than two distinct points give an
 * empty mesh.
 */
export function createTube(points: readonly Vec3[], radius: number, color: Color, sides = 8): Mesh {
  const builder = new MeshBuilder();
  const path = points.filter((p, i) => i === 0 || distance(p, points[i - 1] as Vec3) > 1e-9);
  if (path.length < 2) return builder.build();
  const tangents = path.map((_, i) =>
    normalize(
      sub(path[Math.min(i + 1, path.length - 1)] as Vec3, path[Math.max(i - 1, 0)] as Vec3),
    ),
  );
  const first = tangents[0] as Vec3;
  let u = normalize(cross(first, Math.abs(first[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0]));
  const rings = path.map((centre, k) => {
    const tangent = tangents[k] as Vec3;
    // Parallel transport: drop the part of the last normal along the new tangent.
    u = normalize(sub(u, scale(tangent, dot(u, tangent))));
    const v = cross(tangent, u);
    return Array.from({ length: sides }, (_, i) => {
      const a = (2 * Math.PI * i) / sides;
      return add(centre, add(scale(u, radius * Math.cos(a)), scale(v, radius * Math.sin(a))));
    });
  });
  for (let k = 0; k + 1 < rings.length; k++) {
    const a = rings[k] as Vec3[],
      b = rings[k + 1] as Vec3[];
    for (let i = 0; i < sides; i++) {
      const j = (i + 1) % sides;
      builder.polygon([a[i] as Vec3, a[j] as Vec3, b[j] as Vec3, b[i] as Vec3], color);
    }
  }
  builder.polygon([...(rings[0] as Vec3[])].reverse(), color);
  builder.polygon(rings[rings.length - 1] as Vec3[], color);
  return builder.build();
}

/**
 * Lines of longitude and latitude on a sphere of `radius` (a globe's grid, to read a sphere's
 * shape and turn): `meridians` half-circles from pole to pole and `parallels` circles between the
 * poles (the equator among them when the count is odd). Drawn with gl.LINES.
 */
export function createSphereGrid(
  radius: number,
  color: Color,
  meridians = 12,
  parallels = 5,
  segments = 48,
): Mesh {
  const lines = new MeshBuilder('lines');
  const point = (longitude: number, latitude: number): Vec3 => [
    radius * Math.cos(latitude) * Math.cos(longitude),
    radius * Math.cos(latitude) * Math.sin(longitude),
    radius * Math.sin(latitude),
  ];
  for (let m = 0; m < meridians; m++) {
    const longitude = (2 * Math.PI * m) / meridians;
    for (let s = 0; s < segments / 2; s++) {
      const a = Math.PI * (s / (segments / 2) - 0.5);
      const b = Math.PI * ((s + 1) / (segments / 2) - 0.5);
      lines.segment(point(longitude, a), point(longitude, b), color);
    }
  }
  for (let k = 1; k <= parallels; k++) {
    const latitude = Math.PI * (k / (parallels + 1) - 0.5);
    for (let s = 0; s < segments; s++) {
      lines.segment(
        point((2 * Math.PI * s) / segments, latitude),
        point((2 * Math.PI * (s + 1)) / segments, latitude),
        color,
      );
    }
  }
  return lines.build();
}

function dot(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

function distance(a: Vec3, b: Vec3): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}
