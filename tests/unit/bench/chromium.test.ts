import { describe, expect, it } from 'vitest';
import { benchFlags, gpuMode, GPU_MODES } from '../../../bench/chromium.mjs';
import { CHROMIUM_FLAGS } from '../../e2e/browser.mjs';

describe('the benches’ graphics mode', () => {
  it('is the WebGL fallback unless --gpu says otherwise', () => {
    expect(gpuMode([])).toBe('fallback');
    expect(gpuMode(['--only', 'arcball', '--gpu', 'driver'])).toBe('driver');
    expect(gpuMode(['--gpu', 'fallback'])).toBe('fallback');
  });

  it('stops on a mode it does not know, naming the ones it does', () => {
    expect(() => gpuMode(['--gpu', 'metal'])).toThrow(/fallback, driver; got metal/);
    expect(() => gpuMode(['--gpu'])).toThrow(/--gpu takes one of/);
    expect(() => gpuMode(['--gpu', '--only', 'arcball'])).toThrow(/got --only/);
  });

  it('stops on a near miss instead of measuring the default unawares', () => {
    expect(() => gpuMode(['--gpu=driver'])).toThrow(/after a space.*got --gpu=driver/);
    expect(() => gpuMode(['--gpus', 'driver'])).toThrow(/got --gpus/);
  });

  it('keeps the tests’ flags but their ANGLE backend, which the mode chooses', () => {
    const others = CHROMIUM_FLAGS.filter((flag) => !flag.startsWith('--use-angle='));
    expect(benchFlags('fallback')).toEqual([...others, '--use-angle=swiftshader-webgl']);
    expect(benchFlags('driver')).toEqual([...others, '--use-angle=swiftshader']);
    expect(benchFlags('fallback')).not.toContain('--use-angle=swiftshader');
    // The driver mode is exactly the tests' setup, in another order at most.
    expect([...benchFlags('driver')].sort()).toEqual([...CHROMIUM_FLAGS].sort());
    expect(Object.keys(GPU_MODES)).toEqual(['fallback', 'driver']);
  });
});
