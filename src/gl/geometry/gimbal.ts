/**
 * The parts of a gimbal: rings (a torus with the two pins it turns on), the fixed stand holding the
 * outer ring, and a circle drawn as a thin tube (solid or dashed) for the paths the model's points
 * trace. Every ring lies in its local XY plane and turns about its local X axis, where its pins are.
 * Low-poly on purpose: a whole rig stays under 4000 triangles.
 */
import { MeshBuilder, type Color, type Mesh, type Vec3 } from './mesh';
import { createTorus } from './shapes';

const PIN_SIDES = 6;

/** A cylinder along X from x0 to x1 (a pin or a rod), capped. */
function rod(builder: MeshBuilder, x0: number, x1: number, radius: number, color: Color): void {
  builder.loft(
    [
      [x0, 0, 0],
      [x1, 0, 0],
    ],
    [radius, radius],
    [0, 1, 0],
    [0, 0, 1],
    PIN_SIDES,
    () => color,
  );
}

/**
 * A gimbal ring: a torus of `radius` (to the tube's middle) and `tube` in the XY plane, and the two
 * pins on ±X it turns on, reaching out to `pinReach` (the ring around it). 32 × 6 segments and two
 * pins: 424 triangles.
 */
export function createGimbalRing(
  radius: number,
  tube: number,
  color: Color,
  pinReach: number,
  pinColor: Color = color,
): Mesh {
  const builder = new MeshBuilder().append(createTorus(radius, tube, color, 32, 6));
  const pin = tube * 0.55;
  for (const side of [1, -1])
    rod(builder, side * (radius - tube * 0.5), side * pinReach, pin, pinColor);
  return builder.build();
}

/**
 * The fixed stand that holds the outer ring: two rods along ±X from `radius` out to `reach`, each
 * ending in a block, as the bearings of a real gimbal's frame.
 */
export function createGimbalStand(radius: number, reach: number, color: Color): Mesh {
  const builder = new MeshBuilder();
  const block = 0.09;
  for (const side of [1, -1] as const) {
    rod(builder, side * radius, side * reach, 0.035, color);
    const x0 = side * reach,
      x1 = side * (reach + 2 * block);
    const square: Vec3[] = [
      [x0, -block, -block],
      [x0, block, -block],
      [x0, block, block],
      [x0, -block, block],
    ];
    builder.prism(side > 0 ? square : [...square].reverse(), [x1 - x0, 0, 0], color);
  }
  return builder.build();
}

/**
 * A circle of `radius` in the XY plane drawn as a thin tube of `tube` (`sides` faces around it),
 * whole or dashed (every other of `segments` pieces): a path traced by a point of the model.
 * 64 segments, 4 sides: 512 triangles solid, 256 dashed.
 */
export function createTraceCircle(
  radius: number,
  tube: number,
  color: Color,
  { segments = 64, sides = 4, dashed = false } = {},
): Mesh {
  if (!dashed) return createTorus(radius, tube, color, segments, sides);
  const builder = new MeshBuilder();
  const point = (i: number, j: number): Vec3 => {
    const u = (2 * Math.PI * i) / segments;
    const v = (2 * Math.PI * j) / sides;
    const r = radius + tube * Math.cos(v);
    return [r * Math.cos(u), r * Math.sin(u), tube * Math.sin(v)];
  };
  for (let i = 0; i < segments; i += 2) {
    for (let j = 0; j < sides; j++) {
      builder.polygon([point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)], color);
    }
    // Close each dash at both ends.
    const start = Array.from({ length: sides }, (_, j) => point(i, j));
    const end = Array.from({ length: sides }, (_, j) => point(i + 1, j));
    builder.polygon(start, color);
    builder.polygon(end.reverse(), color);
  }
  return builder.build();
}
