import { describe, expect, it } from 'vitest';
import { modifierConstraint } from '../../../../src/ui/pointer/arcball-control';
import { axisName } from '../../../../src/ui/pointer/arcball-overlay';

const keys = (
  pressed: Partial<Record<'shiftKey' | 'ctrlKey' | 'metaKey' | 'altKey', boolean>>,
) => ({
  shiftKey: false,
  ctrlKey: false,
  metaKey: false,
  altKey: false,
  ...pressed,
});

describe('modifierConstraint', () => {
  it('maps Shift to the camera, Ctrl or ⌘ to the object, Alt to the world', () => {
    expect(modifierConstraint(keys({}))).toBeNull();
    expect(modifierConstraint(keys({ shiftKey: true }))).toBe('camera');
    expect(modifierConstraint(keys({ ctrlKey: true }))).toBe('body');
    expect(modifierConstraint(keys({ metaKey: true }))).toBe('body');
    expect(modifierConstraint(keys({ altKey: true }))).toBe('world');
  });

  it('lets Shift win, then Ctrl, when several are held', () => {
    expect(modifierConstraint(keys({ shiftKey: true, altKey: true, ctrlKey: true }))).toBe(
      'camera',
    );
    expect(modifierConstraint(keys({ ctrlKey: true, altKey: true }))).toBe('body');
  });
});

describe('axisName', () => {
  it('writes body axes in upper case, world axes in lower case, camera axes as directions', () => {
    expect([0, 1, 2].map((i) => axisName('body', i as 0 | 1 | 2))).toEqual(['X', 'Y', 'Z']);
    expect([0, 1, 2].map((i) => axisName('world', i as 0 | 1 | 2))).toEqual(['x', 'y', 'z']);
    expect([0, 1, 2].map((i) => axisName('camera', i as 0 | 1 | 2))).toEqual(['→', '↑', '⊙']);
  });
});
