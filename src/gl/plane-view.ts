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
