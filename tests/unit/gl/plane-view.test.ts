/** The plane's one mapping to the canvas, shared by the shaders (u_view) and the page. */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  canvasToPlane,
  fitView,
  fitZoom,
  gridSteps,
  planeToCanvas,
  snapDrag,
  viewUniform,
  visibleBounds,
} from '../../../src/gl/plane-view';

describe('plane view', () => {
  it('fits the asked half-height, or the half-width on a narrow canvas', () => {
    expect(fitView(800, 600, 2).pixelsPerUnit).toBe(150);
    // 300 px wide cannot show ±2 at 150 px a unit: the width decides.
    expect(fitView(300, 600, 2, 1.5).pixelsPerUnit).toBe(100);
    expect(visibleBounds(fitView(800, 600, 2))).toEqual([-800 / 300, -2, 800 / 300, 2]);
  });

  it('puts 0 at the centre, Re to the right and Im up', () => {
    const view = fitView(800, 600, 2);
    expect(planeToCanvas(view, [0, 0])).toEqual([400, 300]);
    expect(planeToCanvas(view, [1, 0])).toEqual([550, 300]);
    expect(planeToCanvas(view, [0, 1])).toEqual([400, 150]);
  });

  it('canvasToPlane undoes planeToCanvas', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -5, max: 5, noNaN: true }),
        fc.double({ min: -5, max: 5, noNaN: true }),
        (a, b) => {
          const view = fitView(640, 480, 2.5, 0, [0.3, -0.2]);
          const [x, y] = planeToCanvas(view, [a, b]);
          const [re, im] = canvasToPlane(view, x, y);
          expect(re).toBeCloseTo(a, 10);
          expect(im).toBeCloseTo(b, 10);
        },
      ),
    );
  });

  it('u_view sends a plane point where planeToCanvas puts it (clip space, y up)', () => {
    const view = fitView(640, 480, 2.5, 0, [0.3, -0.2]);
    const u = viewUniform(new Float32Array(4), view);
    for (const z of [
      [0, 0],
      [1.5, -2],
      [-3, 0.25],
    ] as const) {
      const clipX = z[0] * u[0]! + u[2]!;
      const clipY = z[1] * u[1]! + u[3]!;
      const [x, y] = planeToCanvas(view, z);
      expect(((clipX + 1) / 2) * view.width).toBeCloseTo(x, 3);
      expect(((1 - clipY) / 2) * view.height).toBeCloseTo(y, 3);
    }
  });
});

describe('snapping a drag', () => {
  it('lands on a half-unit grid line within the tolerance, each coordinate on its own', () => {
    expect(snapDrag([0.98, 0.37], 'cartesian', 0.05)).toEqual([1, 0.37]);
    expect(snapDrag([-0.03, 0.52], 'cartesian', 0.05)).toEqual([0, 0.5]);
    expect(snapDrag([0.9, 0.3], 'cartesian', 0.05)).toEqual([0.9, 0.3]);
    expect(Object.is(snapDrag([-0.01, 0], 'cartesian', 0.05)[0], -0)).toBe(false);
  });

  it('turns a polar point onto a multiple of 15° when near, keeping its length', () => {
    const deg = Math.PI / 180;
    const near = snapDrag([Math.cos(44 * deg), Math.sin(44 * deg)], 'polar', 0.05);
    expect(Math.atan2(near[1], near[0]) / deg).toBeCloseTo(45, 10);
    expect(Math.hypot(...near)).toBeCloseTo(1, 12);
    const far = snapDrag([Math.cos(40 * deg), Math.sin(40 * deg)], 'polar', 0.05);
    expect(Math.atan2(far[1], far[0]) / deg).toBeCloseTo(40, 10);
    expect(snapDrag([0, 0], 'polar', 0.05)).toEqual([0, 0]);
  });
});

describe('grid and zoom', () => {
  it('numbers lines at least ~45 px apart, with minor lines between', () => {
    expect(gridSteps(150)).toEqual({ major: 1, minor: 0.25 });
    expect(gridSteps(96)).toEqual({ major: 1, minor: 0.5 });
    expect(gridSteps(30)).toEqual({ major: 2, minor: 1 });
    expect(gridSteps(12)).toEqual({ major: 5, minor: 1 });
    expect(gridSteps(6)).toEqual({ major: 10, minor: 5 });
    expect(gridSteps(0.5)).toEqual({ major: 100, minor: 50 });
  });

  it('zooms out by powers of 2 just enough to hold every point, and never for none outside', () => {
    // 800×600 showing ±2 vertically: ±2.67 horizontally.
    expect(fitZoom(800, 600, 2, 0, [[1, 1]])).toBe(1);
    expect(fitZoom(800, 600, 2, 0, [[0, 1.9]])).toBe(2);
    expect(fitZoom(800, 600, 2, 0, [[12.5, 0]])).toBe(8);
    expect(fitZoom(800, 600, 2, 0, [[Number.NaN, 1e9]])).toBe(1);
    expect(fitZoom(800, 600, 2, 0, [[1e9, 0]])).toBe(256);
  });
});
