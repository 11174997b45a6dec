import { describe, expect, it } from 'vitest';
import { spreadLabels } from '../../../../src/ui/scene/label-sides';
import type { PlacedLabel } from '../../../../src/ui/scene/stage';

/** A placed label with just the element fields spreadLabels touches. */
function placed(text: string, x: number, y: number, hidden = false): PlacedLabel {
  const element = { hidden, style: { margin: '', transform: '' } } as unknown as HTMLElement;
  return { label: { text, className: '', at: () => [0, 0, 0] }, element, x, y };
}

/** Where the stage will put a label's element: a moved label's box corner. */
const corner = (entry: PlacedLabel) => [entry.x, entry.y];

describe('spreadLabels', () => {
  it('puts a moving label above and right of its point when nothing is there', () => {
    const walker = placed('slerp', 100, 100);
    const far = placed('p', 400, 400);
    spreadLabels([far, walker], (label) => label === walker.label);
    const [left = NaN, top = NaN] = corner(walker);
    expect(left).toBeGreaterThan(100);
    expect(top).toBeLessThan(100);
    expect(walker.element.style.margin).toBe('0px');
    expect(corner(far)).toEqual([400, 400]);
  });

  it('takes another side when a label sits above and right of it', () => {
    const walker = placed('slerp', 100, 100);
    // A fixed label whose box (0.45 em left and 0.7 em above its point) covers that corner.
    const other = placed('−q', 112, 88);
    spreadLabels([other, walker], (label) => label === walker.label);
    const [left = NaN, top = NaN] = corner(walker);
    const width = walker.label.text.length * 0.62 * 15.2;
    const covers = left < 112 + 30 && left + width > 112 - 7 && top < 88 + 12 && top + 19 > 88 - 11;
    expect(covers).toBe(false);
  });

  it('leaves hidden labels alone and does not avoid them', () => {
    const walker = placed('q(s)', 100, 100);
    const behind = placed('j', 112, 88, true);
    spreadLabels([behind, walker], (label) => label !== behind.label);
    const [left = NaN, top = NaN] = corner(walker);
    expect(left).toBeGreaterThan(100);
    expect(top).toBeLessThan(100);
    expect(corner(behind)).toEqual([112, 88]);
  });
});
