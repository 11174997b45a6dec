/**
 * Picking and turning a ring with the pointer, as pure geometry (no DOM): the pointer's ray from
 * the camera, which ring it touches, and the angle a drag sweeps about the ring's axis. The gimbal
 * rig (gimbal-rig.ts) feeds it pointer events.
 *
 * A ring is a circle of radius `radius` about the origin in the plane of its orientation's local X
 * and Y, thickened into a tube of radius `tube` (the torus of createTorus, turned).
 *
 * A drag turns the ring by the angle the pointer sweeps about the ring's axis. Two ways to measure
 * it, picked when the drag starts:
 * - 'plane': the pointer's ray meets the plane through the grabbed point perpendicular to the axis,
 *   and the angle is the one between the grabbed point and that hit, seen along the axis. Exact: the
 *   grabbed point stays under the pointer. Used while that plane faces the camera enough.
 * - 'tangent': when the plane is seen edge-on its hit runs off wildly, so instead the angle is the
 *   one that brings the grabbed point's image nearest to the pointer, sought from the last angle
 *   along the screen direction in which the point would move (the ring acts as a curved slider).
 */
import type { mat4, ReadonlyMat4, ReadonlyQuat, ReadonlyVec3, vec3 } from 'gl-matrix';
import { mat4 as m4 } from 'gl-matrix';
import { quatFromAxisAngle, rotateVec3 } from '../../math/quat';

export interface Ray {
  readonly origin: vec3;
  /** Unit length. */
  readonly direction: vec3;
}

export interface RingShape {
  /** Turns the ring's local plane (X, Y) into place. */
  readonly orientation: ReadonlyQuat;
  readonly radius: number;
  readonly tube: number;
}

/** Where the camera is and how it projects: what turns pointer positions into rays and back. */
export interface View {
  readonly viewProjection: ReadonlyMat4;
  /** The canvas's size in CSS pixels. */
  readonly width: number;
  readonly height: number;
}

export function createRay(): { readonly origin: Float64Array; readonly direction: Float64Array } {
  return { origin: new Float64Array(3), direction: new Float64Array(3) };
}

const inverse: mat4 = new Float64Array(16);
const near = new Float64Array(4);
const far = new Float64Array(4);

/**
 * The ray from the camera through the point (x, y) of the canvas, in CSS pixels from its top left.
 * Returns false (leaving out alone) when the view cannot be inverted.
 */
export function pointerRay(out: Ray, view: View, x: number, y: number): boolean {
  if (!m4.invert(inverse, view.viewProjection as mat4)) return false;
  const ndcX = (2 * x) / view.width - 1;
  const ndcY = 1 - (2 * y) / view.height;
  unproject(near, ndcX, ndcY, -1);
  unproject(far, ndcX, ndcY, 1);
  const dx = (far[0] as number) - (near[0] as number);
  const dy = (far[1] as number) - (near[1] as number);
  const dz = (far[2] as number) - (near[2] as number);
  const length = Math.hypot(dx, dy, dz);
  if (!(length > 0)) return false;
  out.origin[0] = near[0] as number;
  out.origin[1] = near[1] as number;
  out.origin[2] = near[2] as number;
  out.direction[0] = dx / length;
  out.direction[1] = dy / length;
  out.direction[2] = dz / length;
  return true;
}

function unproject(out: Float64Array, x: number, y: number, z: number): void {
  for (let r = 0; r < 4; r++) {
    out[r] =
      (inverse[r] as number) * x +
      (inverse[4 + r] as number) * y +
      (inverse[8 + r] as number) * z +
      (inverse[12 + r] as number);
  }
  const w = out[3] as number;
  out[0] = (out[0] as number) / w;
  out[1] = (out[1] as number) / w;
  out[2] = (out[2] as number) / w;
}

/**
 * Where the point p appears on the canvas, in CSS pixels from its top left: writes x, y to out and
 * returns false when p is behind the camera.
 */
export function projectPoint(out: Float64Array, view: View, p: ReadonlyVec3): boolean {
  const m = view.viewProjection;
  const x = m[0] * p[0] + m[4] * p[1] + m[8] * p[2] + m[12];
  const y = m[1] * p[0] + m[5] * p[1] + m[9] * p[2] + m[13];
  const w = m[3] * p[0] + m[7] * p[1] + m[11] * p[2] + m[15];
  if (!(w > 0)) return false;
  out[0] = ((x / w + 1) / 2) * view.width;
  out[1] = ((1 - y / w) / 2) * view.height;
  return true;
}

export interface RingApproach {
  /** Shortest distance from the ray to the ring's centre circle. */
  distance: number;
  /** How far along the ray that closest point is. */
  t: number;
  /** The closest point of the circle, world coordinates. */
  readonly point: vec3;
}

const SAMPLES = 96;
const e1: vec3 = new Float64Array(3);
const e2: vec3 = new Float64Array(3);
const X: ReadonlyVec3 = [1, 0, 0];
const Y: ReadonlyVec3 = [0, 1, 0];

/**
 * The closest approach between a ray and a ring's centre circle: sampled around the circle, then
 * refined by golden-section search around the best sample (the distance is smooth there).
 */
export function rayRingApproach(out: RingApproach, ray: Ray, ring: RingShape): RingApproach {
  rotateVec3(e1, ring.orientation, X);
  rotateVec3(e2, ring.orientation, Y);
  const at = (phi: number) => distanceToRay(ray, ring.radius, phi);
  let best = 0;
  let bestDistance = Infinity;
  for (let i = 0; i < SAMPLES; i++) {
    const phi = (2 * Math.PI * i) / SAMPLES;
    const d = at(phi);
    if (d < bestDistance) {
      bestDistance = d;
      best = phi;
    }
  }
  // Golden-section search on [best − step, best + step].
  const step = (2 * Math.PI) / SAMPLES;
  const ratio = (Math.sqrt(5) - 1) / 2;
  let lo = best - step,
    hi = best + step;
  let a = hi - ratio * (hi - lo),
    b = lo + ratio * (hi - lo);
  let fa = at(a),
    fb = at(b);
  for (let i = 0; i < 30; i++) {
    if (fa < fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - ratio * (hi - lo);
      fa = at(a);
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + ratio * (hi - lo);
      fb = at(b);
    }
  }
  const phi = (lo + hi) / 2;
  out.distance = Math.min(at(phi), bestDistance);
  if (out.distance === bestDistance) circlePoint(out.point, ring.radius, best);
  else circlePoint(out.point, ring.radius, phi);
  const o = ray.origin,
    d = ray.direction;
  out.t =
    (out.point[0] - o[0]) * d[0] + (out.point[1] - o[1]) * d[1] + (out.point[2] - o[2]) * d[2];
  return out;
}

const onCircle: vec3 = new Float64Array(3);

function circlePoint(out: vec3, radius: number, phi: number): vec3 {
  const c = radius * Math.cos(phi),
    s = radius * Math.sin(phi);
  out[0] = c * e1[0] + s * e2[0];
  out[1] = c * e1[1] + s * e2[1];
  out[2] = c * e1[2] + s * e2[2];
  return out;
}

/** Distance from the circle's point at angle phi to the ray (to its origin if behind it). */
function distanceToRay(ray: Ray, radius: number, phi: number): number {
  circlePoint(onCircle, radius, phi);
  const o = ray.origin,
    d = ray.direction;
  const px = onCircle[0] - o[0],
    py = onCircle[1] - o[1],
    pz = onCircle[2] - o[2];
  const t = Math.max(0, px * d[0] + py * d[1] + pz * d[2]);
  return Math.hypot(px - t * d[0], py - t * d[1], pz - t * d[2]);
}

export interface RingPick {
  readonly index: number;
  /** The grabbed point: the closest point of the ring's centre circle to the ray. */
  readonly point: vec3;
}

/**
 * The ring under the pointer's ray, or null. A ray through a ring's tube hits it, the nearest such
 * ring winning; failing that, the ring the ray passes closest to, relative to a slack of
 * `slackPerDepth` times the distance from the camera (a few pixels, more for a finger).
 */
export function pickRing(
  ray: Ray,
  rings: readonly RingShape[],
  slackPerDepth: number,
): RingPick | null {
  let hit: { index: number; t: number; point: vec3 } | null = null;
  let near: { index: number; score: number; point: vec3 } | null = null;
  const approach: RingApproach = { distance: 0, t: 0, point: new Float64Array(3) };
  for (const [index, ring] of rings.entries()) {
    rayRingApproach(approach, ray, ring);
    if (approach.t <= 0) continue;
    const point = Float64Array.from(approach.point);
    if (approach.distance <= ring.tube) {
      if (!hit || approach.t < hit.t) hit = { index, t: approach.t, point };
      continue;
    }
    const score = (approach.distance - ring.tube) / (slackPerDepth * approach.t);
    if (score <= 1 && (!near || score < near.score)) near = { index, score, point };
  }
  const chosen = hit ?? near;
  return chosen ? { index: chosen.index, point: chosen.point } : null;
}

/** How a drag measures its angle (see the module's comment). */
export type DragMode = 'plane' | 'tangent';

/** Below this |cos| between the ray and the axis, the drag plane counts as seen edge-on. */
const EDGE_ON = 0.25;

const turn = new Float64Array(4);
const current: vec3 = new Float64Array(3);
const ahead: vec3 = new Float64Array(3);
const screenA = new Float64Array(2);
const screenB = new Float64Array(2);

/** The drag of one ring about a fixed world axis through the origin. */
export class RingDrag {
  readonly mode: DragMode;
  /** The angle swept so far, radians (can pass ±π: a drag may go round more than once). */
  swept = 0;
  private readonly axis: Float64Array;
  /** The point that follows the pointer, at the start of the drag. */
  private readonly lever: Float64Array;
  /** The centre of the circle the lever turns on (on the axis). */
  private readonly pivot: Float64Array;
  private lastRaw = 0;

  /**
   * @param axis unit world direction of the ring's axis (through the origin)
   * @param grabbed the picked point of the ring
   * @param radius the ring's radius: a point grabbed too near the axis is moved out to it
   * @param ray the pointer's ray at the start (its angle to the axis picks the mode)
   */
  constructor(axis: ReadonlyVec3, grabbed: ReadonlyVec3, radius: number, ray: Ray) {
    this.axis = Float64Array.from(axis);
    const along = dot(grabbed, axis);
    this.pivot = Float64Array.of(along * axis[0], along * axis[1], along * axis[2]);
    this.lever = Float64Array.from(grabbed);
    const off = distance(grabbed, this.pivot);
    if (off < 0.3 * radius) {
      // Grabbed by the pivot: the point there hardly moves, so lever on the ring's full radius.
      const away =
        off > 1e-9
          ? [0, 1, 2].map((i) => ((grabbed[i] as number) - (this.pivot[i] as number)) / off)
          : perpendicular(axis);
      this.pivot.fill(0);
      for (let i = 0; i < 3; i++) this.lever[i] = radius * (away[i] as number);
    }
    this.mode = Math.abs(dot(ray.direction, axis)) >= EDGE_ON ? 'plane' : 'tangent';
    this.lastRaw = 0;
  }

  /** The pointer moved to (x, y) along `ray`: returns the angle swept since the start. */
  update(ray: Ray, x: number, y: number, view: View): number {
    if (this.mode === 'plane') this.updatePlane(ray);
    else this.updateTangent(x, y, view);
    return this.swept;
  }

  private updatePlane(ray: Ray): void {
    const a = this.axis;
    const facing = dot(ray.direction, a);
    if (Math.abs(facing) < 1e-6) return;
    const o = ray.origin,
      d = ray.direction;
    const t =
      (((this.lever[0] as number) - o[0]) * (a[0] as number) +
        ((this.lever[1] as number) - o[1]) * (a[1] as number) +
        ((this.lever[2] as number) - o[2]) * (a[2] as number)) /
      facing;
    if (!(t > 0)) return;
    // u: from the pivot to the lever at the start; v: from the pivot to the hit.
    const u = [0, 1, 2].map((i) => (this.lever[i] as number) - (this.pivot[i] as number));
    const v = [0, 1, 2].map(
      (i) => (o[i] as number) + t * (d[i] as number) - (this.pivot[i] as number),
    );
    const [ux = 0, uy = 0, uz = 0] = u;
    const [vx = 0, vy = 0, vz = 0] = v;
    const raw = Math.atan2(
      dot([uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx], a),
      dot(u, v),
    );
    this.swept += wrap(raw - this.lastRaw);
    this.lastRaw = raw;
  }

  private updateTangent(x: number, y: number, view: View): void {
    // Gauss–Newton on the screen distance between the pointer and where the lever appears: each
    // step moves the angle along the lever's screen velocity. Measured against the pointer's
    // position (not summed from its steps), so it does not drift.
    const step = 1e-4;
    for (let iteration = 0; iteration < 4; iteration++) {
      quatFromAxisAngle(turn, this.axis, this.swept);
      rotateVec3(current, turn, this.lever);
      quatFromAxisAngle(turn, this.axis, this.swept + step);
      rotateVec3(ahead, turn, this.lever);
      if (!projectPoint(screenA, view, current) || !projectPoint(screenB, view, ahead)) return;
      const tx = ((screenB[0] as number) - (screenA[0] as number)) / step;
      const ty = ((screenB[1] as number) - (screenA[1] as number)) / step;
      const speed2 = tx * tx + ty * ty;
      // A lever moving straight at the camera shows no screen motion: nothing to follow.
      if (speed2 < 1) return;
      const dx = x - (screenA[0] as number),
        dy = y - (screenA[1] as number);
      const delta = Math.max(-0.3, Math.min(0.3, (dx * tx + dy * ty) / speed2));
      this.swept += delta;
      if (Math.abs(delta) < 1e-6) return;
    }
  }
}

function dot(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return (
    (a[0] as number) * (b[0] as number) +
    (a[1] as number) * (b[1] as number) +
    (a[2] as number) * (b[2] as number)
  );
}

function distance(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return Math.hypot(
    (a[0] as number) - (b[0] as number),
    (a[1] as number) - (b[1] as number),
    (a[2] as number) - (b[2] as number),
  );
}

/** Some unit vector perpendicular to the unit vector a. */
function perpendicular(a: ReadonlyVec3): number[] {
  const helper = Math.abs(a[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
  const c = [
    a[1] * (helper[2] as number) - a[2] * (helper[1] as number),
    a[2] * (helper[0] as number) - a[0] * (helper[2] as number),
    a[0] * (helper[1] as number) - a[1] * (helper[0] as number),
  ];
  const length = Math.hypot(...c);
  return c.map((v) => v / length);
}

function wrap(angle: number): number {
  return Math.atan2(Math.sin(angle), Math.cos(angle));
}
