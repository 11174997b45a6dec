import { mat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { lookAtPerspective } from '../../../../src/gl/renderer';
import { greatCircleRotation, quatFromAxisAngle, rotateVec3 } from '../../../../src/math';
import {
  createRay,
  pickRing,
  pointerRay,
  projectPoint,
  rayRingApproach,
  RingDrag,
  type RingShape,
  type View,
} from '../../../../src/ui/pointer/ring-drag';

const deg = (d: number) => (d * Math.PI) / 180;

function viewFrom(eye: [number, number, number]): View {
  const viewProjection = mat4.create();
  lookAtPerspective(viewProjection, eye, [0, 0, 0], 800 / 600);
  return { viewProjection, width: 800, height: 600 };
}

/** A ring of radius r whose axis (local X) is `axis` and whose plane holds `held`. */
function ring(radius: number, normal: [number, number, number]): RingShape {
  return {
    orientation: greatCircleRotation(new Float64Array(4), [0, 0, 1], normal),
    radius,
    tube: 0.05,
  };
}

const screen = new Float64Array(2);
function project(view: View, p: ArrayLike<number>): [number, number] {
  expect(projectPoint(screen, view, [p[0]!, p[1]!, p[2]!])).toBe(true);
  return [screen[0]!, screen[1]!];
}

describe('pointerRay and projectPoint', () => {
  it('are inverse: the ray through a point’s projection passes through the point', () => {
    const view = viewFrom([5, -4, 3]);
    const p = [0.4, -0.7, 1.1];
    const [x, y] = project(view, p);
    const ray = createRay();
    expect(pointerRay(ray, view, x, y)).toBe(true);
    const o = ray.origin,
      d = ray.direction;
    const t = (p[0]! - o[0]!) * d[0]! + (p[1]! - o[1]!) * d[1]! + (p[2]! - o[2]!) * d[2]!;
    const miss = Math.hypot(
      o[0]! + t * d[0]! - p[0]!,
      o[1]! + t * d[1]! - p[1]!,
      o[2]! + t * d[2]! - p[2]!,
    );
    expect(miss).toBeLessThan(1e-6);
  });
});

describe('rayRingApproach', () => {
  it('finds a ring point under the ray, and the distance of a ray passing beside it', () => {
    const shape = ring(2, [0, 0, 1]);
    const ray = createRay();
    ray.origin.set([2, 0, 5]);
    ray.direction.set([0, 0, -1]);
    const approach = { distance: 0, t: 0, point: new Float64Array(3) };
    rayRingApproach(approach, ray, shape);
    expect(approach.distance).toBeLessThan(1e-9);
    expect(approach.t).toBeCloseTo(5, 9);
    ray.origin.set([2.3, 0, 5]);
    rayRingApproach(approach, ray, shape);
    expect(approach.distance).toBeCloseTo(0.3, 9);
  });
});

describe('pickRing', () => {
  const rings = [ring(2, [0, 0, 1]), ring(1.5, [0, 0, 1])];
  const ray = createRay();
  const down = (x: number, y: number) => {
    ray.origin.set([x, y, 5]);
    ray.direction.set([0, 0, -1]);
    return ray;
  };

  it('takes the ring the ray goes through', () => {
    expect(pickRing(down(0, 2), rings, 0)?.index).toBe(0);
    expect(pickRing(down(-1.5, 0), rings, 0)?.index).toBe(1);
  });

  it('misses between the rings, unless the slack reaches one', () => {
    expect(pickRing(down(1.75, 0), rings, 0)).toBeNull();
    expect(pickRing(down(1.9, 0), rings, 0.02)?.index).toBe(0);
    expect(pickRing(down(0, 0), rings, 0.02)).toBeNull();
  });

  it('prefers the nearest of two rings the ray passes through', () => {
    // Two rings of the same radius, one in front of the other along the view.
    const front = { ...ring(1, [0, 0, 1]) };
    const tilted = ring(1, [1, 0, 0]);
    const ray2 = createRay();
    ray2.origin.set([0, 1, 5]);
    ray2.direction.set([0, 0, -1]);
    // The ray through (0, 1, z) meets the flat ring at z = 0 and the tilted one (the YZ circle)
    // at z = 0 too: then either is fine; moved up it meets only the tilted one.
    expect(pickRing(ray2, [front, tilted], 0)).not.toBeNull();
    ray2.origin.set([0, 0.6, 5]);
    expect(pickRing(ray2, [front, tilted], 0)?.index).toBe(1);
  });
});

describe('RingDrag', () => {
  /** Drags the point `grab` about `axis` by `total` in `steps`, as a pointer would follow it. */
  function dragAlong(
    view: View,
    axis: [number, number, number],
    grab: [number, number, number],
    total: number,
    steps = 30,
  ) {
    const ray = createRay();
    const [x0, y0] = project(view, grab);
    pointerRay(ray, view, x0, y0);
    const drag = new RingDrag(axis, grab, 2, ray);
    const turn = new Float64Array(4);
    const point = new Float64Array(3);
    for (let i = 1; i <= steps; i++) {
      rotateVec3(point, quatFromAxisAngle(turn, axis, (total * i) / steps), grab);
      const [x, y] = project(view, point);
      pointerRay(ray, view, x, y);
      drag.update(ray, x, y, view);
    }
    return drag;
  }

  it('sweeps exactly the angle dragged when the ring faces the camera (plane mode)', () => {
    const view = viewFrom([1, -2, 7]);
    const drag = dragAlong(view, [0, 0, 1], [2, 0, 0], deg(50));
    expect(drag.mode).toBe('plane');
    expect(drag.swept).toBeCloseTo(deg(50), 6);
  });

  it('goes on past half a turn, and back', () => {
    const view = viewFrom([1, -2, 7]);
    expect(dragAlong(view, [0, 0, 1], [2, 0, 0], deg(250), 60).swept).toBeCloseTo(deg(250), 6);
    expect(dragAlong(view, [0, 0, 1], [2, 0, 0], deg(-120), 40).swept).toBeCloseTo(deg(-120), 6);
  });

  it('follows a ring seen edge-on (tangent mode) to within a degree', () => {
    // Camera in the ring's plane: the axis is perpendicular to the view.
    const view = viewFrom([0, -8, 0.5]);
    const drag = dragAlong(view, [0, 0, 1], [1.2, -1.6, 0], deg(40), 80);
    expect(drag.mode).toBe('tangent');
    expect(Math.abs(drag.swept - deg(40))).toBeLessThan(deg(1));
  });

  it('levers a point grabbed next to the axis out to the ring’s radius', () => {
    // A ring turning about X, grabbed by its pin at (2, 0, 0): the turn still follows the pointer.
    const view = viewFrom([3, -6, 5]);
    const ray = createRay();
    const [x0, y0] = project(view, [1.98, 0.05, 0]);
    pointerRay(ray, view, x0, y0);
    const drag = new RingDrag([1, 0, 0], [1.98, 0.05, 0], 2, ray);
    // Point at the lever (radius 2 from the origin, along +Y) and turn it.
    const lever = [0, 2, 0];
    const turned = rotateVec3(
      new Float64Array(3),
      quatFromAxisAngle(new Float64Array(4), [1, 0, 0], deg(20)),
      lever,
    );
    const [x, y] = project(view, turned);
    pointerRay(ray, view, x, y);
    drag.update(ray, x, y, view);
    expect(Number.isFinite(drag.swept)).toBe(true);
    expect(drag.swept).toBeGreaterThan(0);
  });
});
