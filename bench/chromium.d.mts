/** Types of chromium.mjs, for the unit test that imports it. */
import type { Browser } from '@playwright/test';

export type GpuMode = 'fallback' | 'driver';
export declare const GPU_MODES: Readonly<Record<GpuMode, readonly string[]>>;
export declare function gpuMode(argv?: readonly string[]): GpuMode;
export declare function benchFlags(mode?: GpuMode): string[];
export declare function chromiumPath(): string | undefined;
export declare function chromiumExecutable(): string;
export declare function launchChromium(
  extraArgs?: readonly string[],
  mode?: GpuMode,
): Promise<Browser>;
