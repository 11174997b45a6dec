/**
 * The gimbal-lock slide's comparison: turn α by some amount, or γ by the same amount, and see how
 * far apart the two orientations end. At a lock where α + γ counts they meet when γ turns the same
 * way as α; where α − γ counts (the outer and inner axes pointing opposite ways, e.g. X-Y-Z at
 * β = −90° or Z-X-Z at β = 180°) γ must turn the other way.
 */
import type { ReadonlyVec3 } from 'gl-matrix';
import { quatFromEuler } from '../../math/euler';
import { lockSign, type AxisOrder } from '../../math/gimbal';
import { rotationAngleBetween } from '../../math/sphere';

export interface NudgeComparison {
  /** γ's turn, radians: +nudge where α + γ counts, −nudge where α − γ does. */
  gammaNudge: number;
  /** The angle between the two orientations, radians: 0 at the lock. */
  apart: number;
}

const byAlpha = new Float64Array(4);
const byGamma = new Float64Array(4);

/**
 * Turns α by `nudgeInRadians` in one copy of `angles`, γ by the same amount (signed as the lock
 * nearest to β pairs the two axes) in another, and measures the rotation between the two.
 */
export function compareNudges(
  out: NudgeComparison,
  angles: ReadonlyVec3,
  order: AxisOrder,
  nudgeInRadians: number,
): NudgeComparison {
  out.gammaNudge = lockSign(angles, order) * nudgeInRadians;
  quatFromEuler(byAlpha, [angles[0] + nudgeInRadians, angles[1], angles[2]], order);
  quatFromEuler(byGamma, [angles[0], angles[1], angles[2] + out.gammaNudge], order);
  out.apart = rotationAngleBetween(byAlpha, byGamma);
  return out;
}
