/**
 * A low-poly airplane whose orientation cannot be mistaken: an orange nose, a dark canopy on top, a
 * purple tail fin pointing up, and navigation lights on the wing tips (red on the left, green on the
 * right, as on real aircraft).
 *
 * Body axes (right-handed): nose along +X, left wing along +Y, up along +Z. So yaw turns about Z,
 * pitch about Y and roll about X, the intrinsic Z-Y-X sequence of aeronautics. The airplane spans
 * about 2.3 units nose to tail and 2 from wing tip to wing tip. Under 400 triangles.
 */
import { MeshBuilder, type Color, type Mesh, type Vec3 } from './mesh';

const BODY: Color = [0.86, 0.87, 0.89];
// Neither colour is an axis colour (red, green, blue are the axes').
const NOSE: Color = [0.96, 0.52, 0.12];
const WING: Color = [0.55, 0.62, 0.72];
const CANOPY: Color = [0.12, 0.16, 0.24];
const FIN: Color = [0.55, 0.33, 0.75];
const LEFT_LIGHT: Color = [0.9, 0.1, 0.1];
const RIGHT_LIGHT: Color = [0.1, 0.75, 0.25];

export function createAirplane(): Mesh {
  const b = new MeshBuilder();
  // Fuselage: an octagonal loft from the tail (−X) to the nose tip (+X); the last ring is the nose.
  const stations: Vec3[] = [
    [-1.1, 0, 0.05],
    [-0.7, 0, 0.02],
    [0.45, 0, 0],
    [0.8, 0, 0],
    [1.2, 0, 0],
  ];
  b.loft(stations, [0.05, 0.12, 0.13, 0.1, 0], [0, 1, 0], [0, 0, 1], 8, (segment) =>
    segment === 3 ? NOSE : BODY,
  );

  // Canopy: a low dark wedge on top of the fuselage, just behind the nose.
  const canopy: Vec3[] = [
    [0.25, -0.07, 0.1],
    [0.7, -0.05, 0.07],
    [0.7, 0.05, 0.07],
    [0.25, 0.07, 0.1],
  ];
  b.prism(canopy, [0, 0, 0.07], CANOPY);

  // Main wings: swept trapezoids, thin, through the fuselage; the tips carry the lights.
  const wing = (side: 1 | -1, light: Color) => {
    const outline: Vec3[] = [
      [0.35, 0, -0.02],
      [0.1, side * 0.98, -0.02],
      [-0.1, side * 0.98, -0.02],
      [-0.25, 0, -0.02],
    ];
    b.prism(side > 0 ? outline : [...outline].reverse(), [0, 0, 0.035], WING);
    const tip: Vec3[] = [
      [0.1, side * 0.98, -0.025],
      [0.08, side * 1.04, -0.025],
      [-0.1, side * 1.04, -0.025],
      [-0.1, side * 0.98, -0.025],
    ];
    b.prism(side > 0 ? tip : [...tip].reverse(), [0, 0, 0.045], light);
  };
  wing(1, LEFT_LIGHT);
  wing(-1, RIGHT_LIGHT);

  // Horizontal tail.
  for (const side of [1, -1] as const) {
    const outline: Vec3[] = [
      [-0.8, 0, 0.04],
      [-0.98, side * 0.4, 0.04],
      [-1.1, side * 0.4, 0.04],
      [-1.1, 0, 0.04],
    ];
    b.prism(side > 0 ? outline : [...outline].reverse(), [0, 0, 0.03], WING);
  }

  // Vertical fin, up (+Z): an outline in the XZ plane extruded across Y.
  const fin: Vec3[] = [
    [-0.72, -0.02, 0.1],
    [-1.1, -0.02, 0.1],
    [-1.14, -0.02, 0.5],
    [-0.98, -0.02, 0.5],
  ];
  b.prism(fin, [0, 0.04, 0], FIN);
  return b.build();
}
