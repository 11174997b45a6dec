/**
 * Meshes as plain arrays, built on the CPU and uploaded by `createGpuMesh`. Flat-shaded: each face
 * has its own vertices and normal, which gives the low-poly look that reads well as 3D and costs
 * little on SwiftShader.
 */

export type Vec3 = readonly [number, number, number];
export type Color = readonly [number, number, number];

export interface Mesh {
  readonly positions: Float32Array<ArrayBuffer>;
  readonly normals: Float32Array<ArrayBuffer>;
  readonly colors: Float32Array<ArrayBuffer>;
  readonly indices: Uint16Array<ArrayBuffer> | Uint32Array<ArrayBuffer>;
  /** Triangles (three indices each) or line segments (two each). */
  readonly mode: 'triangles' | 'lines';
}

/** Number of triangles (or segments, for a line mesh). */
export function primitiveCount(mesh: Mesh): number {
  return mesh.indices.length / (mesh.mode === 'lines' ? 2 : 3);
}

/** Colours of the axes, the same as the site's CSS (X red, Y green, Z blue). */
export const AXIS_COLORS: readonly [Color, Color, Color] = [
  [0.843, 0.149, 0.239],
  [0.106, 0.6, 0.545],
  [0.18, 0.435, 0.875],
];

export function sub(a: Vec3, b: Vec3): Vec3 {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

export function cross(a: Vec3, b: Vec3): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

export function normalize(v: Vec3): Vec3 {
  const length = Math.hypot(v[0], v[1], v[2]) || 1;
  return [v[0] / length, v[1] / length, v[2] / length];
}

export function add(a: Vec3, b: Vec3): Vec3 {
  return [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
}

export function scale(v: Vec3, s: number): Vec3 {
  return [v[0] * s, v[1] * s, v[2] * s];
}

/** Collects vertices and faces, then packs them into typed arrays. */
export class MeshBuilder {
  private readonly positions: number[] = [];
  private readonly normals: number[] = [];
  private readonly colors: number[] = [];
  private readonly indices: number[] = [];

  constructor(private readonly mode: 'triangles' | 'lines' = 'triangles') {}

  get vertexCount(): number {
    return this.positions.length / 3;
  }

  vertex(position: Vec3, normal: Vec3, color: Color): number {
    this.positions.push(...position);
    this.normals.push(...normal);
    this.colors.push(...color);
    return this.vertexCount - 1;
  }

  /** A flat polygon (convex, counter-clockwise seen from the side its normal points to). */
  polygon(points: readonly Vec3[], color: Color): this {
    if (points.length < 3) return this;
    const [p0, p1, p2] = points as [Vec3, Vec3, Vec3];
    const normal = normalize(cross(sub(p1, p0), sub(p2, p0)));
    const first = this.vertexCount;
    for (const p of points) this.vertex(p, normal, color);
    for (let i = 1; i < points.length - 1; i++) this.indices.push(first, first + i, first + i + 1);
    return this;
  }

  /** A line segment (line meshes only); its "normal" is unused by lighting with ambient 1. */
  segment(a: Vec3, b: Vec3, color: Color): this {
    const normal = normalize(sub(b, a));
    this.indices.push(this.vertex(a, normal, color), this.vertex(b, normal, color));
    return this;
  }

  /**
   * A closed prism: the polygon `outline` (counter-clockwise seen from `+offset`) and its copy moved
   * by `offset`, joined by side faces.
   */
  prism(outline: readonly Vec3[], offset: Vec3, color: Color, sideColor: Color = color): this {
    const top = outline.map((p) => add(p, offset));
    this.polygon(top, color);
    this.polygon([...outline].reverse(), color);
    for (let i = 0; i < outline.length; i++) {
      const j = (i + 1) % outline.length;
      this.polygon(
        [outline[i] as Vec3, outline[j] as Vec3, top[j] as Vec3, top[i] as Vec3],
        sideColor,
      );
    }
    return this;
  }

  /**
   * A lofted tube along a path of rings: ring k is a regular polygon of `sides` corners with
   * centre `centers[k]`, radius `radii[k]`, in the plane spanned by `u` and `v`. A radius of 0 makes
   * a point (a cone tip). Open ends are capped.
   */
  loft(
    centers: readonly Vec3[],
    radii: readonly number[],
    u: Vec3,
    v: Vec3,
    sides: number,
    colorOf: (segment: number) => Color,
  ): this {
    // Rings run counter-clockwise seen along the path, so faces wind outward.
    const along = sub(centers[centers.length - 1] as Vec3, centers[0] as Vec3);
    const w = cross(u, v);
    if (w[0] * along[0] + w[1] * along[1] + w[2] * along[2] < 0) [u, v] = [v, u];
    const ring = (k: number): Vec3[] =>
      Array.from({ length: sides }, (_, i) => {
        const a = (2 * Math.PI * i) / sides;
        const r = radii[k] as number;
        return add(centers[k] as Vec3, add(scale(u, r * Math.cos(a)), scale(v, r * Math.sin(a))));
      });
    for (let k = 0; k + 1 < centers.length; k++) {
      const a = ring(k),
        b = ring(k + 1);
      const color = colorOf(k);
      for (let i = 0; i < sides; i++) {
        const j = (i + 1) % sides;
        const ai = a[i] as Vec3,
          aj = a[j] as Vec3,
          bi = b[i] as Vec3,
          bj = b[j] as Vec3;
        if ((radii[k] as number) === 0) this.polygon([ai, bj, bi], color);
        else if ((radii[k + 1] as number) === 0) this.polygon([ai, aj, bi], color);
        else this.polygon([ai, aj, bj, bi], color);
      }
    }
    const last = centers.length - 1;
    if ((radii[0] as number) > 0) this.polygon(ring(0).reverse(), colorOf(0));
    if ((radii[last] as number) > 0) this.polygon(ring(last), colorOf(last - 1));
    return this;
  }

  /** Appends another mesh's faces, optionally moved by a function of each position and normal. */
  append(mesh: Mesh, transform?: (p: Vec3, n: Vec3) => [Vec3, Vec3]): this {
    const first = this.vertexCount;
    for (let i = 0; i < mesh.positions.length; i += 3) {
      let p: Vec3 = [
        mesh.positions[i] as number,
        mesh.positions[i + 1] as number,
        mesh.positions[i + 2] as number,
      ];
      let n: Vec3 = [
        mesh.normals[i] as number,
        mesh.normals[i + 1] as number,
        mesh.normals[i + 2] as number,
      ];
      if (transform) [p, n] = transform(p, n);
      const c: Color = [
        mesh.colors[i] as number,
        mesh.colors[i + 1] as number,
        mesh.colors[i + 2] as number,
      ];
      this.vertex(p, n, c);
    }
    for (const index of mesh.indices) this.indices.push(first + index);
    return this;
  }

  build(): Mesh {
    const large = this.vertexCount > 65535;
    return {
      positions: new Float32Array(this.positions),
      normals: new Float32Array(this.normals),
      colors: new Float32Array(this.colors),
      indices: large ? new Uint32Array(this.indices) : new Uint16Array(this.indices),
      mode: this.mode,
    };
  }
}
