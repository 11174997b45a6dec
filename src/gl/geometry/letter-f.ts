/**
 * A flat letter F in the plane z = 0: a shape with no symmetry, so any turn or mirror of it shows.
 * Three rectangles (stem, top arm, middle arm), counter-clockwise seen from +z.
 */
import { MeshBuilder, type Color, type Mesh, type Vec3 } from './mesh';

/** The F's rectangles as [left, bottom, right, top], for a letter 1 unit tall with its corner at 0. */
export const LETTER_F_BOXES: readonly (readonly [number, number, number, number])[] = [
  [0, 0, 0.2, 1], // stem
  [0.2, 0.8, 0.68, 1], // top arm
  [0.2, 0.42, 0.52, 0.6], // middle arm
];

/** The F `size` units tall, its lower-left corner at `corner`. */
export function createLetterF(
  color: Color,
  corner: readonly [number, number] = [0, 0],
  size = 1,
): Mesh {
  const builder = new MeshBuilder();
  for (const [left, bottom, right, top] of LETTER_F_BOXES) {
    const at = (x: number, y: number): Vec3 => [corner[0] + x * size, corner[1] + y * size, 0];
    builder.polygon([at(left, bottom), at(right, bottom), at(right, top), at(left, top)], color);
  }
  return builder.build();
}
