import { describe, expect, it } from 'vitest';
import { dot4, sameRotation } from '../../../../src/math';
import {
  applyMove,
  arcBetween,
  frameAxis,
  headingFromStart,
  MOVES,
  pathOfMove,
  poseFromFrame,
  principalAngle,
  type MoveKind,
} from '../../../../src/slides/spheres/walk';

const deg = (d: number) => (d * Math.PI) / 180;
const v3 = () => new Float64Array(3);
/** On the equator at longitude 0, facing north. */
const START = poseFromFrame([0, 0, 1], [1, 0, 0]);

function walk(moves: readonly [MoveKind, number][], start = START): Float64Array {
  const pose = Float64Array.from(start);
  for (const [kind, size] of moves) applyMove(pose, pose, kind, size);
  return pose;
}

describe('the walker’s frame', () => {
  it('poseFromFrame gives the frame asked for, left = up × forward', () => {
    expect(Array.from(frameAxis(v3(), START, 0))).toEqual([
      expect.closeTo(0, 15),
      expect.closeTo(0, 15),
      expect.closeTo(1, 15),
    ]);
    const left = frameAxis(v3(), START, 1);
    expect(left[1]).toBeCloseTo(-1, 15);
    expect(frameAxis(v3(), START, 2)[0]).toBeCloseTo(1, 15);
  });

  it('each move turns about its own body axis, which it leaves in place', () => {
    const axisOf: Record<MoveKind, 0 | 1 | 2> = {
      forward: 1,
      back: 1,
      'step-left': 0,
      'step-right': 0,
      'turn-left': 2,
      'turn-right': 2,
    };
    for (const kind of MOVES) {
      const after = walk([[kind, deg(20)]]);
      const axis = axisOf[kind];
      const before = frameAxis(v3(), START, axis);
      const now = frameAxis(v3(), after, axis);
      for (let i = 0; i < 3; i++) expect(now[i]).toBeCloseTo(before[i] as number, 14);
    }
  });

  it('forward tips up toward forward, a left side step toward left, a left turn swings forward to the left', () => {
    const up = (pose: Float64Array) => frameAxis(v3(), pose, 2);
    expect(up(walk([['forward', deg(30)]]))[2]).toBeCloseTo(Math.sin(deg(30)), 14);
    expect(up(walk([['step-left', deg(30)]]))[1]).toBeCloseTo(-Math.sin(deg(30)), 14);
    const forward = frameAxis(v3(), walk([['turn-left', deg(90)]]), 0);
    expect(forward[1]).toBeCloseTo(-1, 14);
  });
});

describe('walking straight ahead', () => {
  it('N steps of 360°/N come home with the same rotation, and the quaternion is −q', () => {
    for (const n of [1, 4, 12, 24, 360]) {
      const pose = walk(
        Array.from({ length: n }, () => ['forward', deg(360 / n)] as [MoveKind, number]),
      );
      expect(sameRotation(pose, START, 1e-12)).toBe(true);
      expect(dot4(pose, START)).toBeCloseTo(-1, 12);
      expect(arcBetween(frameAxis(v3(), pose, 2), frameAxis(v3(), START, 2))).toBeLessThan(1e-12);
    }
  });

  it('twice around gives q itself back', () => {
    const pose = walk(Array.from({ length: 48 }, () => ['forward', deg(15)] as [MoveKind, number]));
    expect(dot4(pose, START)).toBeCloseTo(1, 12);
  });

  it('over the north point, the frame moves smoothly and the heading from the start stays 0', () => {
    const pose = Float64Array.from(START);
    let previous = frameAxis(v3(), pose, 0);
    for (let k = 0; k < 36; k++) {
      applyMove(pose, pose, 'forward', deg(5));
      const forward = frameAxis(v3(), pose, 0);
      // Each 5° step turns every axis by at most 5°.
      expect(arcBetween(previous, forward)).toBeLessThan(deg(5) + 1e-12);
      previous = forward;
      const heading = headingFromStart(pose, START);
      if (k === 35)
        expect(heading).toBeNull(); // 180°: the antipode
      else expect(heading).toBeCloseTo(0, 12);
    }
  });

  it('side steps and backward steps do not change the heading either; turns do', () => {
    const pose = walk([
      ['step-left', deg(40)],
      ['back', deg(25)],
      ['step-right', deg(10)],
    ]);
    // Not a straight line overall: three great-circle legs enclose an area with the way back.
    const heading = headingFromStart(pose, START);
    expect(heading).not.toBeNull();
    const turned = walk([['turn-left', deg(33)]]);
    expect(headingFromStart(turned, START)).toBeCloseTo(deg(33), 12);
    expect(headingFromStart(walk([['turn-right', deg(200)]]), START)).toBeCloseTo(deg(160), 12);
  });
});

describe('holonomy: a loop comes back turned by its area', () => {
  it('the octant triangle (90°, left 90°, three times) comes back facing the same way after 270° of turns', () => {
    const loop: [MoveKind, number][] = [];
    for (let k = 0; k < 3; k++) loop.push(['forward', deg(90)], ['turn-left', deg(90)]);
    const pose = walk(loop);
    expect(arcBetween(frameAxis(v3(), pose, 2), frameAxis(v3(), START, 2))).toBeLessThan(1e-12);
    const heading = headingFromStart(pose, START) as number;
    expect(heading).toBeCloseTo(0, 12);
    // ψ − Σ turns ≡ the area enclosed, 4π/8 = π/2 (spherical excess 3·90° − 180°).
    expect(principalAngle(heading - deg(270))).toBeCloseTo(Math.PI / 2, 12);
  });

  it('a small triangle walked to the right encloses a negative area', () => {
    // Side a = 30°, equilateral: corner angle A = acos(cos a / (1 + cos a)), exterior π − A.
    const a = deg(30);
    const corner = Math.acos(Math.cos(a) / (1 + Math.cos(a)));
    const loop: [MoveKind, number][] = [];
    for (let k = 0; k < 3; k++) loop.push(['forward', a], ['turn-right', Math.PI - corner]);
    const pose = walk(loop);
    expect(arcBetween(frameAxis(v3(), pose, 2), frameAxis(v3(), START, 2))).toBeLessThan(1e-12);
    const excess = 3 * corner - Math.PI;
    const heading = headingFromStart(pose, START) as number;
    expect(principalAngle(heading + 3 * (Math.PI - corner))).toBeCloseTo(-excess, 12);
  });
});

describe('helpers', () => {
  it('principalAngle keeps (−π, π]', () => {
    expect(principalAngle(Math.PI)).toBeCloseTo(Math.PI, 15);
    expect(principalAngle(-Math.PI)).toBeCloseTo(Math.PI, 15);
    expect(principalAngle(deg(370))).toBeCloseTo(deg(10), 14);
    expect(principalAngle(deg(-190))).toBeCloseTo(deg(170), 14);
  });

  it('pathOfMove samples a step and none for a turn', () => {
    const points = pathOfMove(START, 'forward', deg(90), deg(10));
    expect(points).toHaveLength(9);
    expect(points[8]?.[2]).toBeCloseTo(1, 14);
    expect(pathOfMove(START, 'turn-left', deg(90), deg(10))).toEqual([]);
  });
});
