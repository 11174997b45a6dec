/**
 * Where the complex plane sits on a canvas: one mapping, shared by the WebGL drawing (as the
 * `u_view` uniform) and the page (handles, labels, pointer positions), so the two always agree.
 * Pure: no DOM, no GL.
 */

/** A point of the plane, [re, im]. */
export type PlanePoint = readonly [number, number];

export interface PlaneView {
  /** The canvas's size in CSS pixels. */
  readonly width: number;
  readonly height: number;
  /** CSS pixels per unit of the plane (the same along both axes: circles stay round). */
  readonly pixelsPerUnit: number;
  /** The point of the plane at the canvas's centre. */
  readonly centre: PlanePoint;
}

/**
 * The view that shows `halfHeight` units above and below `centre`, on a canvas of this size; a
 * narrow canvas keeps at least `halfWidth` units left and right of it instead.
 */
export function fitView(
  width: number,
  height: number,
  halfHeight: number,
  halfWidth = 0,
  centre: PlanePoint = [0, 0],
): PlaneView {
  const w = Math.max(1, width),
    h = Math.max(1, height);
  const byHeight = h / (2 * halfHeight);
  const byWidth = halfWidth > 0 ? w / (2 * halfWidth) : Infinity;
  return { width: w, height: h, pixelsPerUnit: Math.min(byHeight, byWidth), centre };
}

/** The CSS-pixel position (from the canvas's top-left corner, y down) of the plane point z. */
export function planeToCanvas(view: PlaneView, z: PlanePoint): [number, number] {
  return [
    view.width / 2 + (z[0] - view.centre[0]) * view.pixelsPerUnit,
    view.height / 2 - (z[1] - view.centre[1]) * view.pixelsPerUnit,
  ];
}

/** The plane point under the CSS-pixel position (x, y) of the canvas. */
export function canvasToPlane(view: PlaneView, x: number, y: number): [number, number] {
  return [
    view.centre[0] + (x - view.width / 2) / view.pixelsPerUnit,
    view.centre[1] - (y - view.height / 2) / view.pixelsPerUnit,
  ];
}

/** The plane's visible rectangle: [left, bottom, right, top] in plane units. */
export function visibleBounds(view: PlaneView): [number, number, number, number] {
  const [left, top] = canvasToPlane(view, 0, 0);
  const [right, bottom] = canvasToPlane(view, view.width, view.height);
  return [left, bottom, right, top];
}

/**
 * `u_view` for the shaders: clip = z · (sx, sy) + (ox, oy). Written into `out` (4 floats).
 */
export function viewUniform(out: Float32Array, view: PlaneView): Float32Array {
  const sx = (2 * view.pixelsPerUnit) / view.width;
  const sy = (2 * view.pixelsPerUnit) / view.height;
  out[0] = sx;
  out[1] = sy;
  out[2] = -view.centre[0] * sx;
  out[3] = -view.centre[1] * sy;
  return out;
}

/**
 * Where a dragged point lands: on a grid line (multiples of `step`) when within `tolerance` of it
 * in that coordinate, or for 'polar' points, on a multiple of 15° when within `tolerance` along the
 * circle. Pure, for tests.
 */
export function snapDrag(
  to: PlanePoint,
  keys: 'cartesian' | 'polar',
  tolerance: number,
  step = 0.5,
): [number, number] {
  if (keys === 'polar') {
    const r = Math.hypot(to[0], to[1]);
    if (r === 0) return [to[0], to[1]];
    const angle = Math.atan2(to[1], to[0]);
    const notch = Math.PI / 12;
    const nearest = Math.round(angle / notch) * notch;
    if (Math.abs(angle - nearest) * r > tolerance) return [to[0], to[1]];
    return [r * Math.cos(nearest), r * Math.sin(nearest)];
  }
  const snap = (x: number) => {
    const nearest = Math.round(x / step) * step;
    return Math.abs(x - nearest) <= tolerance ? nearest + 0 : x;
  };
  return [snap(to[0]), snap(to[1])];
}

/**
 * The grid's spacing at this scale: lines every `minor` unit, numbered every `major`, with the
 * numbered lines at least about 45 CSS pixels apart (1, 2, 5, 10, 20, 50 … units).
 */
export function gridSteps(pixelsPerUnit: number): { major: number; minor: number } {
  if (pixelsPerUnit >= 140) return { major: 1, minor: 0.25 };
  for (let decade = 1; decade < 1e9; decade *= 10) {
    for (const m of [1, 2, 5]) {
      const major = m * decade;
      // 1 → halves, 2 → ones, 5 → ones, 10 → fives, 20 → tens, 50 → tens …
      if (major * pixelsPerUnit >= 45)
        return { major, minor: m === 1 ? major / 2 : m === 2 ? major / 2 : major / 5 };
    }
  }
  return { major: 1e9, minor: 1e9 };
}

/** How far out the view may zoom: the base extent times 2, 4, … up to this. */
export const MAX_ZOOM = 256;

/**
 * The smallest zoom-out (1, 2, 4, … MAX_ZOOM) of the view with `halfHeight` (and `halfWidth`) at
 * which every point is inside the picture, with a margin of 8% of each side.
 */
export function fitZoom(
  width: number,
  height: number,
  halfHeight: number,
  halfWidth: number,
  points: readonly PlanePoint[],
): number {
  for (let zoom = 1; zoom < MAX_ZOOM; zoom *= 2) {
    const [left, bottom, right, top] = visibleBounds(
      fitView(width, height, halfHeight * zoom, halfWidth * zoom),
    );
    const inside = points.every(
      (p) =>
        !Number.isFinite(p[0]) ||
        !Number.isFinite(p[1]) ||
        (p[0] >= left * 0.92 &&
          p[0] <= right * 0.92 &&
          p[1] >= bottom * 0.92 &&
          p[1] <= top * 0.92),
    );
    if (inside) return zoom;
  }
  return MAX_ZOOM;
}
