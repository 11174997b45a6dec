/**
 * A cube with coloured, lettered faces: each face is tinted by its axis (X red, Y green, Z blue;
 * lighter on the + side, darker on the − side) and carries its name ("+X", "−Y", …) in raised
 * strokes, so every orientation of it can be read at a glance.
 */
import {
  AXIS_COLORS,
  MeshBuilder,
  add,
  cross,
  scale,
  type Color,
  type Mesh,
  type Vec3,
} from './mesh';

type Stroke = readonly [number, number, number, number];

/** A stroke font on the unit cell [0, 1]²: each glyph a few straight bars. */
const GLYPHS: Readonly<Record<string, readonly Stroke[]>> = {
  X: [
    [0, 0, 1, 1],
    [0, 1, 1, 0],
  ],
  Y: [
    [0, 1, 0.5, 0.5],
    [1, 1, 0.5, 0.5],
    [0.5, 0.5, 0.5, 0],
  ],
  Z: [
    [0, 1, 1, 1],
    [1, 1, 0, 0],
    [0, 0, 1, 0],
  ],
  '+': [
    [0.5, 0.15, 0.5, 0.85],
    [0.15, 0.5, 0.85, 0.5],
  ],
  '-': [[0.15, 0.5, 0.85, 0.5]],
};

function mix(a: Color, b: Color, t: number): Color {
  return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
}

const WHITE: Color = [1, 1, 1];
const BLACK: Color = [0, 0, 0];

/** Faces: normal, and the in-plane "up" for its label. */
const FACES: readonly { axis: 0 | 1 | 2; sign: 1 | -1; up: Vec3 }[] = [
  { axis: 0, sign: 1, up: [0, 0, 1] },
  { axis: 0, sign: -1, up: [0, 0, 1] },
  { axis: 1, sign: 1, up: [0, 0, 1] },
  { axis: 1, sign: -1, up: [0, 0, 1] },
  { axis: 2, sign: 1, up: [0, 1, 0] },
  { axis: 2, sign: -1, up: [0, 1, 0] },
];

/** The cube of side `size`, centred at the origin. About 100 triangles. */
export function createCube(size = 1): Mesh {
  const builder = new MeshBuilder();
  const h = size / 2;
  for (const { axis, sign, up } of FACES) {
    const normal: Vec3 = [0, 0, 0].map((_, i) => (i === axis ? sign : 0)) as unknown as Vec3;
    const right = cross(up, normal);
    const centre = scale(normal, h);
    const corner = (x: number, y: number): Vec3 => add(centre, add(scale(right, x), scale(up, y)));
    const base = AXIS_COLORS[axis];
    const faceColor = sign > 0 ? mix(base, WHITE, 0.15) : mix(base, BLACK, 0.35);
    builder.polygon([corner(-h, -h), corner(h, -h), corner(h, h), corner(-h, h)], faceColor);

    // The label, "+X" or "−X", just above the face.
    const label = [sign > 0 ? '+' : '-', 'XYZ'[axis] as string];
    const glyph = size * 0.28;
    const width = size * 0.045;
    const lift = scale(normal, size * 0.004);
    label.forEach((character, index) => {
      const left = (index - label.length / 2) * glyph * 1.15 + glyph * 0.075;
      for (const [x0, y0, x1, y1] of GLYPHS[character] ?? []) {
        const a = corner(left + x0 * glyph, (y0 - 0.5) * glyph);
        const b = corner(left + x1 * glyph, (y1 - 0.5) * glyph);
        const direction = [b[0] - a[0], b[1] - a[1], b[2] - a[2]] as const;
        const length = Math.hypot(...direction);
        const across = scale(
          cross(normal, [direction[0] / length, direction[1] / length, direction[2] / length]),
          width / 2,
        );
        const extend = scale(direction, width / 2 / length);
        const a2 = add(add(a, lift), scale(extend, -1));
        const b2 = add(add(b, lift), extend);
        builder.polygon(
          [
            add(a2, scale(across, -1)),
            add(b2, scale(across, -1)),
            add(b2, across),
            add(a2, across),
          ],
          WHITE,
        );
      }
    });
  }
  return builder.build();
}
