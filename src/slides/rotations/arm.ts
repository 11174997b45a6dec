/**
 * The articulated arm of the first slide: a base that turns about the vertical axis, a shoulder and
 * an elbow that bend, each joint a rotation composed onto the one before it,
 *   q1 = R(z, θ1),  q2 = q1 · R(y, θ2),  q3 = q2 · R(y, θ3),
 * so each link is placed by the product of the rotations of every joint below it.
 */
import type { quat, vec3 } from 'gl-matrix';
import {
  createAxes,
  createSphere,
  MeshBuilder,
  type Color,
  type Mesh,
  type Vec3,
} from '../../gl/geometry';
import { hamilton, quatFromAxisAngle, rotateVec3 } from '../../math/quat';

export const BASE_HEIGHT = 0.35;
export const LINK_LENGTHS = [1.1, 0.9] as const;
/** How far the two fingers reach beyond the end of the forearm. */
export const FINGER_LENGTH = 0.18;

export interface ArmPose {
  /** Orientation of each joint's frame: base, upper arm, forearm (tool). */
  readonly frames: readonly [quat, quat, quat];
  /** Positions of the shoulder, the elbow and the tool tip. */
  readonly joints: readonly [vec3, vec3, vec3];
}

// The shoulder and the elbow turn about their own y axis: by the right-hand rule a positive angle
// tips the arm down, a negative one lifts it.
const Y: Vec3 = [0, 1, 0];

/** Forward kinematics: the three joint angles to every frame and joint position. */
export function armPose(angles: readonly [number, number, number]): ArmPose {
  const q1 = quatFromAxisAngle(new Float64Array(4), [0, 0, 1], angles[0]);
  const q2 = hamilton(
    new Float64Array(4),
    q1,
    quatFromAxisAngle(new Float64Array(4), Y, angles[1]),
  );
  const q3 = hamilton(
    new Float64Array(4),
    q2,
    quatFromAxisAngle(new Float64Array(4), Y, angles[2]),
  );
  const shoulder = Float64Array.of(0, 0, BASE_HEIGHT);
  const along = (q: quat, length: number, from: vec3) => {
    const step = rotateVec3(new Float64Array(3), q, [length, 0, 0]);
    return Float64Array.of(from[0] + step[0], from[1] + step[1], from[2] + step[2]);
  };
  const elbow = along(q2, LINK_LENGTHS[0], shoulder);
  const tip = along(q3, LINK_LENGTHS[1], elbow);
  return { frames: [q1, q2, q3], joints: [shoulder, elbow, tip] };
}

/** A box along +X from 0 to `length`, square section of half-width `w`. */
function link(length: number, w: number, color: Color): Mesh {
  const section: Vec3[] = [
    [0, -w, -w],
    [0, w, -w],
    [0, w, w],
    [0, -w, w],
  ];
  return new MeshBuilder().prism(section, [length, 0, 0], color).build();
}

export const ARM_COLORS = {
  base: [0.36, 0.42, 0.5] as Color,
  upper: [0.86, 0.55, 0.2] as Color,
  fore: [0.46, 0.36, 0.7] as Color,
  joint: [0.22, 0.24, 0.28] as Color,
  floor: [0.72, 0.72, 0.7] as Color,
};

export function armMeshes() {
  const base = new MeshBuilder()
    .loft(
      [
        [0, 0, 0],
        [0, 0, BASE_HEIGHT * 0.6],
      ],
      [0.32, 0.26],
      [1, 0, 0],
      [0, 1, 0],
      16,
      () => ARM_COLORS.base,
    )
    .build();
  // The tool: two fingers at the end of the forearm.
  const tool = new MeshBuilder();
  for (const side of [1, -1]) {
    const finger: Vec3[] = [
      [0, side * 0.05 - 0.02, -0.03],
      [0, side * 0.05 + 0.02, -0.03],
      [0, side * 0.05 + 0.02, 0.03],
      [0, side * 0.05 - 0.02, 0.03],
    ];
    tool.prism(finger, [FINGER_LENGTH, 0, 0], ARM_COLORS.joint);
  }
  // A floor grid (lines) for depth and a sense of "up".
  const grid = new MeshBuilder('lines');
  for (let i = -4; i <= 4; i++) {
    grid.segment([i * 0.5, -2, 0], [i * 0.5, 2, 0], ARM_COLORS.floor);
    grid.segment([-2, i * 0.5, 0], [2, i * 0.5, 0], ARM_COLORS.floor);
  }
  return {
    base,
    upper: link(LINK_LENGTHS[0], 0.07, ARM_COLORS.upper),
    fore: link(LINK_LENGTHS[1], 0.055, ARM_COLORS.fore),
    joint: createSphere(0.11, ARM_COLORS.joint, 16, 8),
    tool: tool.build(),
    axes: createAxes(0.45),
    worldAxes: createAxes(0.8),
    grid: grid.build(),
  };
}
