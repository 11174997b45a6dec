import { describe, expect, it } from 'vitest';
import {
  addKey,
  DEFAULT_KEYS,
  joints,
  keysField,
  MAX_KEYS,
  MIN_KEYS,
  moveKey,
  removeKey,
  retimeKey,
  speedCurve,
  splineOf,
  timeRange,
  turnKey,
  type Key,
} from '../../../../src/slides/multi-key-interpolation/keys';
import { defineState } from '../../../../src/ui/demo/url-state';

const state = defineState({ keys: keysField });

describe('keys in the URL', () => {
  it('round-trips a list of timed keys', () => {
    const keys: Key[] = [
      { time: 0, q: [0, 0, 0, 1] },
      { time: 1.25, q: [1, 0, 0, 0] },
      { time: 2, q: [0, 0.6, 0, 0.8] },
    ];
    const text = state.serialize({ keys });
    expect(text).toBe('keys=0,0,0,0,1;1.25,1,0,0,0;2,0,0.6,0,0.8');
    const back = state.parse(text);
    expect(back.notices).toEqual([]);
    expect(back.values.keys).toEqual(keys);
    expect(state.serialize({ keys: DEFAULT_KEYS })).toBe('');
  });

  it('refuses keys whose times do not increase, or a malformed key, with the default', () => {
    for (const raw of ['0,0,0,0,1;0,1,0,0,0;1,0,1,0,0', '0,0,0,0,1;1,0,0,0;2,0,0,0,1', 'abc']) {
      const { values, notices } = state.parse(`keys=${encodeURIComponent(raw)}`);
      expect(values.keys).toEqual(DEFAULT_KEYS);
      expect(notices[0]?.kind).toBe('invalid');
      expect(JSON.stringify(notices[0]?.message)).not.toMatch(/NaN|Infinity|undefined/);
    }
  });
});

describe('editing keys', () => {
  it('adds a key halfway to the next one, on the spline, up to MAX_KEYS', () => {
    const added = addKey(DEFAULT_KEYS, 0, 'squad');
    expect(added).toHaveLength(DEFAULT_KEYS.length + 1);
    expect(added[1]?.time).toBe(0.5);
    let keys = DEFAULT_KEYS;
    for (let i = 0; i < 10; i++) keys = addKey(keys, keys.length - 1, 'slerp');
    expect(keys).toHaveLength(MAX_KEYS);
    expect(keys[keys.length - 1]?.time).toBe(6);
  });

  it('removes keys down to MIN_KEYS', () => {
    let keys = DEFAULT_KEYS;
    for (let i = 0; i < 10; i++) keys = removeKey(keys, 0);
    expect(keys).toHaveLength(MIN_KEYS);
    expect(keys[0]).toEqual(DEFAULT_KEYS[DEFAULT_KEYS.length - MIN_KEYS]);
  });

  it('reorders orientations, keeping the times in place', () => {
    const moved = moveKey(DEFAULT_KEYS, 1, 1);
    expect(moved[1]).toEqual({ time: DEFAULT_KEYS[1]?.time, q: DEFAULT_KEYS[2]?.q });
    expect(moved[2]).toEqual({ time: DEFAULT_KEYS[2]?.time, q: DEFAULT_KEYS[1]?.q });
    expect(moveKey(DEFAULT_KEYS, 0, -1)).toBe(DEFAULT_KEYS);
  });

  it('retimes a key only between its neighbours', () => {
    expect(timeRange(DEFAULT_KEYS, 1)).toEqual({ min: 0.1, max: 2.9 });
    expect(retimeKey(DEFAULT_KEYS, 1, 2)?.[1]?.time).toBe(2);
    expect(retimeKey(DEFAULT_KEYS, 1, 3)).toBeNull();
    expect(retimeKey(DEFAULT_KEYS, 1, Number.NaN)).toBeNull();
  });

  it('turns a key to a unit quaternion as the URL keeps it', () => {
    const turned = turnKey(DEFAULT_KEYS, 2, [0, 0, 0, 2]);
    expect(turned[2]?.q).toEqual([0, 0, 0, 1]);
  });
});

describe('angular speed at the joints', () => {
  const spline = splineOf(DEFAULT_KEYS);

  it('jumps at every inner key for piecewise slerp, not for SQUAD', () => {
    const slerp = joints(spline, 'slerp');
    const squad = joints(spline, 'squad');
    expect(slerp).toHaveLength(DEFAULT_KEYS.length - 2);
    for (const joint of slerp) expect(Math.abs(joint.after - joint.before)).toBeGreaterThan(0.05);
    for (const joint of squad)
      expect(Math.abs(joint.after - joint.before)).toBeLessThan(0.02 * joint.after);
  });

  it('is constant along each slerp segment', () => {
    const { times, speeds } = speedCurve(spline, 'slerp', 200);
    const inFirst = speeds.filter((_, i) => (times[i] as number) < 0.99);
    expect(Math.max(...inFirst) - Math.min(...inFirst)).toBeLessThan(1e-4);
    expect(speeds.every(Number.isFinite)).toBe(true);
  });
});
