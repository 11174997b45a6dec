/**
 * Flat 2D drawing for the complex plane, built on the CPU each frame and drawn by `PlaneRenderer`
 * in one call: strokes (polylines with mitred joins, dashed or not), arrows, discs and filled convex
 * polygons. Pure: it only fills a vertex array (no GL here), so it is tested in Node.
 *
 * Smooth edges without multisampling (which software WebGL does not afford): every vertex carries
 * its distance, in device pixels, from the middle of its stroke or the centre of its disc, and the
 * fragment shader fades the last pixel out (`shaders/plane.frag`). Sizes are given in CSS pixels,
 * positions in plane units.
 */
import type { PlanePoint } from './plane-view';

/** A colour with opacity, each in 0..1. */
export type Rgba = readonly [number, number, number, number];

/** x, y (plane units); local x, local y, half width or radius (device pixels); r, g, b, a. */
export const FLOATS_PER_VERTEX = 9;

/** Miter joins longer than this many half widths are cut (a hairpin would spike). */
const MITER_LIMIT = 3;
/** How far past the nominal edge the geometry reaches, device pixels: room for the fade. */
const FRINGE = 1;
/** A radius no fragment reaches: full coverage everywhere (fills). */
const SOLID = 1e4;

export interface StrokeOptions {
  /** Joins the last point back to the first. */
  readonly closed?: boolean;
  /** Dash and gap lengths, CSS pixels. */
  readonly dash?: readonly [number, number];
}

export class PlanePainter {
  private data = new Float32Array(2048 * FLOATS_PER_VERTEX);
  private count = 0;
  /** CSS pixels per plane unit, and device pixels per CSS pixel, for the frame being built. */
  private pixelsPerUnit = 100;
  private pixelRatio = 1;

  /** Starts a frame: forgets what was drawn and takes the frame's scale. */
  begin(pixelsPerUnit: number, pixelRatio = 1): this {
    this.count = 0;
    this.pixelsPerUnit = pixelsPerUnit > 0 ? pixelsPerUnit : 1;
    this.pixelRatio = pixelRatio > 0 ? pixelRatio : 1;
    return this;
  }

  /** The vertices so far (a view into the painter's own storage, valid until the next call). */
  get vertices(): Float32Array {
    return this.data.subarray(0, this.count * FLOATS_PER_VERTEX);
  }

  get vertexCount(): number {
    return this.count;
  }

  /** Plane units per CSS pixel at this frame's scale. */
  unitsPerPixel(): number {
    return 1 / this.pixelsPerUnit;
  }

  /** A polyline `widthCss` wide, mitred at the joins, butt at the ends; dashed on request. */
  stroke(
    points: readonly PlanePoint[],
    widthCss: number,
    color: Rgba,
    options: StrokeOptions = {},
  ): this {
    const clean = dedupe(points);
    if (clean.length < 2) return this;
    const closed = options.closed === true && clean.length > 2;
    if (options.dash) {
      for (const piece of dashes(clean, closed, options.dash, this.pixelsPerUnit))
        this.solidStroke(piece, widthCss, color, false);
      return this;
    }
    return this.solidStroke(clean, widthCss, color, closed);
  }

  /** A straight segment. */
  segment(
    a: PlanePoint,
    b: PlanePoint,
    widthCss: number,
    color: Rgba,
    dash?: readonly [number, number],
  ): this {
    return this.stroke([a, b], widthCss, color, dash ? { dash } : {});
  }

  /** The circle of `radius` plane units about `centre`. */
  circle(
    centre: PlanePoint,
    radius: number,
    widthCss: number,
    color: Rgba,
    dash?: readonly [number, number],
  ): this {
    const points = arcPoints(centre, radius, 0, 2 * Math.PI, this.segmentsFor(radius, 2 * Math.PI));
    points.pop(); // the closing point repeats the first
    return this.stroke(points, widthCss, color, { closed: true, ...(dash ? { dash } : {}) });
  }

  /** The arc of `radius` about `centre` from angle `from` to `to` (radians; either direction). */
  arc(
    centre: PlanePoint,
    radius: number,
    from: number,
    to: number,
    widthCss: number,
    color: Rgba,
    dash?: readonly [number, number],
  ): this {
    const points = arcPoints(centre, radius, from, to, this.segmentsFor(radius, to - from));
    return this.stroke(points, widthCss, color, dash ? { dash } : {});
  }

  /**
   * An arrow from `from` toward `target` with a head `headCss` long, its tip `gapCss` short of
   * `target` (to stop at the rim of a point drawn there). Arrows shorter than their head get a
   * smaller head.
   */
  arrow(
    from: PlanePoint,
    target: PlanePoint,
    widthCss: number,
    color: Rgba,
    headCss = 12,
    gapCss = 0,
  ): this {
    const dx = target[0] - from[0],
      dy = target[1] - from[1];
    const full = Math.hypot(dx, dy);
    if (!(full > 0) || !Number.isFinite(full)) return this;
    const ux = dx / full,
      uy = dy / full;
    const length = Math.max(full - gapCss / this.pixelsPerUnit, full * 0.4);
    const to: PlanePoint = [from[0] + ux * length, from[1] + uy * length];
    const head = Math.min(headCss / this.pixelsPerUnit, 0.6 * length);
    const halfBase = head * 0.42;
    const base: PlanePoint = [to[0] - ux * head, to[1] - uy * head];
    // The shaft stops inside the head, so no butt end shows beside it.
    const shaftEnd: PlanePoint = [to[0] - ux * head * 0.7, to[1] - uy * head * 0.7];
    this.solidStroke([from, shaftEnd], widthCss, color, false);
    const left: PlanePoint = [base[0] - uy * halfBase, base[1] + ux * halfBase];
    const right: PlanePoint = [base[0] + uy * halfBase, base[1] - ux * halfBase];
    this.fill([to, left, right], color);
    // A thin outline in the same colour gives the head smooth edges too.
    return this.solidStroke([to, left, right], 1, color, true);
  }

  /** A filled disc `radiusCss` CSS pixels across, at a plane point. */
  disc(centre: PlanePoint, radiusCss: number, color: Rgba): this {
    const radius = radiusCss * this.pixelRatio;
    const reach = radius + FRINGE;
    const units = reach / this.pixelRatio / this.pixelsPerUnit;
    const corners: [number, number][] = [
      [-1, -1],
      [1, -1],
      [1, 1],
      [-1, -1],
      [1, 1],
      [-1, 1],
    ];
    for (const [sx, sy] of corners)
      this.vertex(
        centre[0] + sx * units,
        centre[1] + sy * units,
        sx * reach,
        sy * reach,
        radius,
        color,
      );
    return this;
  }

  /** A filled convex polygon (a fan from its first corner). */
  fill(points: readonly PlanePoint[], color: Rgba): this {
    const first = points[0];
    if (!first) return this;
    for (let i = 1; i + 1 < points.length; i++) {
      const b = points[i] as PlanePoint,
        c = points[i + 1] as PlanePoint;
      this.vertex(first[0], first[1], 0, 0, SOLID, color);
      this.vertex(b[0], b[1], 0, 0, SOLID, color);
      this.vertex(c[0], c[1], 0, 0, SOLID, color);
    }
    return this;
  }

  /** Enough straight pieces that an arc looks round at this scale (about one per 4 CSS px). */
  private segmentsFor(radius: number, sweep: number): number {
    const pixels = Math.abs(radius * sweep) * this.pixelsPerUnit;
    return Math.max(4, Math.min(256, Math.ceil(pixels / 4)));
  }

  private solidStroke(
    points: readonly PlanePoint[],
    widthCss: number,
    color: Rgba,
    closed: boolean,
  ): this {
    const n = points.length;
    if (n < 2) return this;
    const half = (widthCss * this.pixelRatio) / 2;
    const reach = half + FRINGE;
    const toUnits = 1 / this.pixelRatio / this.pixelsPerUnit;
    // Each point's offset direction (the miter), scaled so the edges stay `reach` from the line.
    const offsets: [number, number][] = [];
    for (let i = 0; i < n; i++) {
      const p = points[i] as PlanePoint;
      const prev = closed ? points[(i - 1 + n) % n] : points[i - 1];
      const next = closed ? points[(i + 1) % n] : points[i + 1];
      const din = prev ? unit(p[0] - prev[0], p[1] - prev[1]) : null;
      const dout = next ? unit(next[0] - p[0], next[1] - p[1]) : null;
      const a = din ?? dout,
        b = dout ?? din;
      if (!a || !b) return this;
      let tx = a[0] + b[0],
        ty = a[1] + b[1];
      const t = Math.hypot(tx, ty);
      // A full turn back (t = 0): use the incoming segment's normal.
      if (t < 1e-9) [tx, ty] = a;
      else [tx, ty] = [tx / t, ty / t];
      const mx = -ty,
        my = tx;
      // The miter's length over the half width is 1 / cos(half the turn).
      const cos = mx * -a[1] + my * a[0];
      const scale = Math.min(MITER_LIMIT, 1 / Math.max(cos, 1e-6));
      offsets.push([mx * scale * reach * toUnits, my * scale * reach * toUnits]);
    }
    const pieces = closed ? n : n - 1;
    for (let i = 0; i < pieces; i++) {
      const j = (i + 1) % n;
      const p = points[i] as PlanePoint,
        q = points[j] as PlanePoint;
      const op = offsets[i] as [number, number],
        oq = offsets[j] as [number, number];
      const pl = [p[0] + op[0], p[1] + op[1]] as const,
        pr = [p[0] - op[0], p[1] - op[1]] as const,
        ql = [q[0] + oq[0], q[1] + oq[1]] as const,
        qr = [q[0] - oq[0], q[1] - oq[1]] as const;
      this.vertex(pl[0], pl[1], reach, 0, half, color);
      this.vertex(pr[0], pr[1], -reach, 0, half, color);
      this.vertex(ql[0], ql[1], reach, 0, half, color);
      this.vertex(ql[0], ql[1], reach, 0, half, color);
      this.vertex(pr[0], pr[1], -reach, 0, half, color);
      this.vertex(qr[0], qr[1], -reach, 0, half, color);
    }
    return this;
  }

  private vertex(
    x: number,
    y: number,
    localX: number,
    localY: number,
    radius: number,
    color: Rgba,
  ): void {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    if ((this.count + 1) * FLOATS_PER_VERTEX > this.data.length) {
      const bigger = new Float32Array(this.data.length * 2);
      bigger.set(this.data);
      this.data = bigger;
    }
    const d = this.data;
    let k = this.count * FLOATS_PER_VERTEX;
    d[k++] = x;
    d[k++] = y;
    d[k++] = localX;
    d[k++] = localY;
    d[k++] = radius;
    d[k++] = color[0];
    d[k++] = color[1];
    d[k++] = color[2];
    d[k] = color[3];
    this.count++;
  }
}

function unit(x: number, y: number): [number, number] | null {
  const length = Math.hypot(x, y);
  return length > 0 ? [x / length, y / length] : null;
}

/** The points without consecutive repeats (a zero-length piece has no direction). */
function dedupe(points: readonly PlanePoint[]): PlanePoint[] {
  const out: PlanePoint[] = [];
  for (const p of points) {
    if (!Number.isFinite(p[0]) || !Number.isFinite(p[1])) continue;
    const last = out[out.length - 1];
    if (!last || Math.abs(last[0] - p[0]) > 1e-12 || Math.abs(last[1] - p[1]) > 1e-12) out.push(p);
  }
  return out;
}

/** Points along an arc, `segments` pieces, both ends included. */
export function arcPoints(
  centre: PlanePoint,
  radius: number,
  from: number,
  to: number,
  segments: number,
): [number, number][] {
  const out: [number, number][] = [];
  for (let i = 0; i <= segments; i++) {
    const angle = from + ((to - from) * i) / segments;
    out.push([centre[0] + radius * Math.cos(angle), centre[1] + radius * Math.sin(angle)]);
  }
  return out;
}

/** The "on" pieces of a dashed polyline, as polylines of their own. */
export function dashes(
  points: readonly PlanePoint[],
  closed: boolean,
  [onCss, offCss]: readonly [number, number],
  pixelsPerUnit: number,
): PlanePoint[][] {
  const on = Math.max(onCss, 0.5) / pixelsPerUnit,
    off = Math.max(offCss, 0) / pixelsPerUnit;
  const path = closed ? [...points, points[0] as PlanePoint] : [...points];
  const pieces: PlanePoint[][] = [];
  let drawing = true;
  let left = on;
  let current: PlanePoint[] = [path[0] as PlanePoint];
  for (let i = 0; i + 1 < path.length; i++) {
    let a = path[i] as PlanePoint;
    const b = path[i + 1] as PlanePoint;
    let length = Math.hypot(b[0] - a[0], b[1] - a[1]);
    while (length > left) {
      const t = left / length;
      const cut: PlanePoint = [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];
      if (drawing) {
        current.push(cut);
        pieces.push(current);
      }
      current = [cut];
      length -= left;
      a = cut;
      drawing = !drawing;
      left = drawing ? on : off;
    }
    left -= length;
    if (drawing) current.push(b);
  }
  if (drawing && current.length > 1) pieces.push(current);
  return pieces;
}
