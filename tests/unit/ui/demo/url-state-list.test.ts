/** The list field of the URL state (`;`-separated items of one field), used for animation keys. */
import { describe, expect, it } from 'vitest';
import { defineState, list, number, quaternion } from '../../../../src/ui/demo/url-state';

const increasing = (items: readonly number[]) =>
  items.every((v, i) => i === 0 || v > (items[i - 1] as number))
    ? null
    : { pt: 'Precisam crescer.', en: 'They must increase.' };

const state = defineState({
  times: list(number({ min: 0, max: 10, default: 0, step: 0.01 }), {
    default: [0, 1, 2],
    minCount: 2,
    maxCount: 4,
    what: { pt: 'um tempo', en: 'a time' },
    rule: increasing,
  }),
  qs: list(quaternion({ default: [0, 0, 0, 1] }), {
    default: [[0, 0, 0, 1]],
    minCount: 1,
    maxCount: 3,
    what: { pt: 'um quatérnio', en: 'a quaternion' },
  }),
});

describe('list field', () => {
  it('reads ;-separated items and writes the canonical form, nothing for the default', () => {
    const { values, notices } = state.parse('?times=0;0.5;4.25&qs=1,0,0,0;0,1,0,0');
    expect(values.times).toEqual([0, 0.5, 4.25]);
    expect(values.qs).toEqual([
      [1, 0, 0, 0],
      [0, 1, 0, 0],
    ]);
    expect(notices).toEqual([]);
    expect(state.serialize(values)).toBe('times=0;0.5;4.25&qs=1,0,0,0;0,1,0,0');
    expect(state.serialize({ times: [0, 1, 2] })).toBe('');
    expect(state.serialize({ times: [0, 1 / 3] })).toBe('times=0;0.33');
  });

  it('refuses a wrong count, a bad item or a broken rule as a whole, keeping the default', () => {
    const cases: [string, string][] = [
      ['times=1', 'It had 1 item.'],
      ['times=0;1;2;3;4', 'It had 5 items.'],
      ['times=', 'It had 0 items.'],
      ['times=0;abc;2', 'Item 2'],
      ['times=0;2;1', 'They must increase'],
      ['qs=0,0,0,0', 'Item 1'],
    ];
    for (const [query, words] of cases) {
      const { values, notices } = state.parse(query);
      expect(values.times).toEqual([0, 1, 2]);
      expect(values.qs).toEqual([[0, 0, 0, 1]]);
      expect(notices).toHaveLength(1);
      expect(notices[0]?.kind).toBe('invalid');
      expect(notices[0]?.message.en).toContain(words);
      expect(notices[0]?.message.en).toContain('Using the default (0;1;2)'.slice(0, 17));
      expect(JSON.stringify(notices[0]?.message)).not.toMatch(/NaN|Infinity|undefined/);
    }
  });

  it('keeps the notice of a clamped or normalized item', () => {
    const clamped = state.parse('times=0;12');
    expect(clamped.values.times).toEqual([0, 10]);
    expect(clamped.notices[0]?.kind).toBe('clamped');
    const normalized = state.parse('qs=0,0,0,2');
    expect(normalized.values.qs).toEqual([[0, 0, 0, 1]]);
    expect(normalized.notices[0]?.kind).toBe('normalized');
  });

  it('writes a value that breaks its count or rule as the default, never NaN', () => {
    expect(state.serialize({ times: [2, 1] })).toBe('');
    expect(state.serialize({ times: [0, 1, 2, 3, 4] })).toBe('');
    expect(state.serialize({ times: [0, Number.NaN] })).toBe('');
    expect(state.serialize({ times: 'x' as unknown as number[] })).toBe('');
  });

  it('refuses a default outside its own rules (a programming error)', () => {
    const time = number({ min: 0, max: 1, default: 0 });
    const what = { pt: 'um tempo', en: 'a time' };
    expect(() => list(time, { default: [0], minCount: 2, maxCount: 3, what })).toThrow(RangeError);
    expect(() =>
      list(time, { default: [1, 0], minCount: 2, maxCount: 3, what, rule: increasing }),
    ).toThrow(RangeError);
  });
});
