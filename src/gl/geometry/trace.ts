/**
 * Meshes for paths drawn in space: a thin tube along a polyline (a 1-pixel GL line is too faint to
 * read on a projector) and a wire sphere of meridians and parallels to draw such paths on.
 */
import {
  add,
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
 * A tube of `radius` along the polyline `points` (packed x, y, z), `sides` faces around: 2·sides
 * triangles a segment. Each ring is carried along the path by parallel transport, so the tube does
 * not twist; repeated points are skipped, and a path that never moves gives an empty mesh.
 */
export function createTube(
  points: ArrayLike<number>,
  radius: number,
  color: Color,
  sides = 6,
): Mesh {
  const path: Vec3[] = [];
  for (let i = 0; i + 2 < points.length; i += 3) {
    const p: Vec3 = [points[i] as number, points[i + 1] as number, points[i + 2] as number];
    const last = path[path.length - 1];
    if (!last || Math.hypot(...sub(p, last)) > 1e-9) path.push(p);
  }
  const builder = new MeshBuilder();
  if (path.length < 2) return builder.build();
  const tangent = (i: number): Vec3 =>
    normalize(
      sub(path[Math.min(i + 1, path.length - 1)] as Vec3, path[Math.max(i - 1, 0)] as Vec3),
    );
  // The first ring's direction: any vector perpendicular to the first tangent.
  const t0 = tangent(0);
  let u = normalize(cross(t0, Math.abs(t0[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0]));
  let previous: Vec3[] | null = null;
  for (let i = 0; i < path.length; i++) {
    const t = tangent(i);
    // Parallel transport: the previous ring's direction, made perpendicular to this tangent.
    const along = u[0] * t[0] + u[1] * t[1] + u[2] * t[2];
    const projected = sub(u, scale(t, along));
    if (Math.hypot(...projected) > 1e-9) u = normalize(projected);
    const v = cross(t, u);
    const center = path[i] as Vec3;
    const ring = Array.from({ length: sides }, (_, k) => {
      const a = (2 * Math.PI * k) / sides;
      return add(center, add(scale(u, radius * Math.cos(a)), scale(v, radius * Math.sin(a))));
    });
    if (previous) {
      for (let k = 0; k < sides; k++) {
        const j = (k + 1) % sides;
        builder.polygon(
          [previous[k] as Vec3, previous[j] as Vec3, ring[j] as Vec3, ring[k] as Vec3],
          color,
        );
      }
    }
    previous = ring;
  }
  return builder.build();
}

/**
 * A sphere of lines about the origin: `meridians` half-circles from pole to pole (Z up) and the
 * parallels every `180° / (parallels + 1)` of latitude, each drawn with `segments` segments.
 */
export function createWireSphere(
  radius: number,
  color: Color,
  meridians = 12,
  parallels = 5,
  segments = 48,
): Mesh {
  const builder = new MeshBuilder('lines');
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
      builder.segment(point(longitude, a), point(longitude, b), color);
    }
  }
  for (let p = 1; p <= parallels; p++) {
    const latitude = Math.PI * (p / (parallels + 1) - 0.5);
    for (let s = 0; s < segments; s++) {
      builder.segment(
        point((2 * Math.PI * s) / segments, latitude),
        point((2 * Math.PI * (s + 1)) / segments, latitude),
        color,
      );
    }
  }
  return builder.build();
}
