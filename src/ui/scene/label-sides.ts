/**
 * Labels of points that move, kept off the other labels: each takes the side of its point (right
 * or left, above or below) where its box covers the others' boxes least. The boxes are estimated
 * from the letters, not measured: measuring would be a layout in every frame.
 */
import type { PlacedLabel, StageLabel } from './stage';

/** A label's em in CSS pixels (0.95rem), its letters' mean width and its height, in em. */
const EM = 15.2;
const LETTER = 0.62;
const HEIGHT = 1.25;
/**
 * Where the box's corner may sit from the point, in em: right or left, above or below, and the
 * same a step farther out for a crowded picture (a phone's), tried in that order.
 */
const SIDES = [
  [0.4, -1.3],
  [0.4, 0.1],
  [-0.4, -1.3],
  [-0.4, 0.1],
  [1.1, -2],
  [1.1, 0.8],
  [-1.1, -2],
  [-1.1, 0.8],
] as const;

interface Box {
  left: number;
  top: number;
  width: number;
}

/** How much the segments [a, a + la] and [b, b + lb] share. */
const overlap = (a: number, la: number, b: number, lb: number) =>
  Math.max(0, Math.min(a + la, b + lb) - Math.max(a, b));

const widthOf = (label: StageLabel) => (label.text.length * LETTER + 0.3) * EM;

/**
 * Moves the labels `moves` picks to their best side, in order, each seeing those moved before it
 * where they went and the others where the stage puts them (its labels' margins in site.css).
 */
export function spreadLabels(
  placed: readonly PlacedLabel[],
  moves: (label: StageLabel) => boolean,
): void {
  const boxes = new Map<PlacedLabel, Box>();
  for (const entry of placed) {
    if (entry.element.hidden) continue;
    const { x, y, label } = entry;
    boxes.set(entry, { left: x - 0.45 * EM, top: y - 0.7 * EM, width: widthOf(label) });
  }
  for (const [entry, box] of boxes) {
    if (!moves(entry.label)) continue;
    let least = Infinity;
    let best = box;
    for (const [dx, dy] of SIDES) {
      const left = entry.x + dx * EM - (dx < 0 ? box.width : 0);
      const top = entry.y + dy * EM;
      let covered = 0;
      for (const [other, b] of boxes) {
        if (other !== entry)
          covered +=
            overlap(left, box.width, b.left, b.width) *
            overlap(top, HEIGHT * EM, b.top, HEIGHT * EM);
      }
      if (covered < least) {
        least = covered;
        best = { left, top, width: box.width };
      }
    }
    boxes.set(entry, best);
    // The stage puts the element at (x, y): here the box's corner, with no margins of its own.
    entry.x = best.left;
    entry.y = best.top;
    if (entry.element.style.margin !== '0px') entry.element.style.margin = '0px';
  }
}
