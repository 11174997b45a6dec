/**
 * The parts of a scene built around a sphere of directions: a glass shell (drawn last, see-through,
 * so what is inside and behind stays visible), a globe's grid to read its turn, and small balls
 * that mark points on it.
 */
import type { ReadonlyQuat, ReadonlyVec3 } from 'gl-matrix';
import { createGpuMesh, type GpuMesh } from '../../gl/buffers';
import { createSphere, createWireSphere, type Color } from '../../gl/geometry';
import type { MeshRenderer } from '../../gl/renderer';

const GLASS: Color = [0.78, 0.85, 0.95];
const GRID: Color = [0.7, 0.74, 0.8];

/**
 * Draws whatever `draw` draws blended at `alpha` (constant alpha: the lesson's shader writes opaque
 * colour) and without writing depth, so later and nearer things are not hidden by it.
 */
export function drawTranslucent(gl: WebGL2RenderingContext, alpha: number, draw: () => void): void {
  gl.enable(gl.BLEND);
  gl.blendColor(0, 0, 0, alpha);
  gl.blendFunc(gl.CONSTANT_ALPHA, gl.ONE_MINUS_CONSTANT_ALPHA);
  gl.depthMask(false);
  draw();
  gl.depthMask(true);
  gl.disable(gl.BLEND);
}

/** A see-through sphere of `radius` about the origin, with its grid. */
export class GlassSphere {
  private shell: GpuMesh | undefined;
  private grid: GpuMesh | undefined;

  constructor(readonly radius: number) {}

  /** Makes its GL objects (again after a lost context); returns itself, for `withResources`. */
  setup(gl: WebGL2RenderingContext): this {
    // 32 × 16: 960 triangles; the grid 12 meridians and 5 parallels in lines.
    this.shell = createGpuMesh(gl, createSphere(this.radius, GLASS, 32, 16));
    this.grid = createGpuMesh(gl, createWireSphere(this.radius * 1.002, GRID, 12, 5));
    return this;
  }

  /** The grid lines (opaque): draw with the other opaque things. */
  drawGrid(renderer: MeshRenderer): void {
    if (this.grid) renderer.draw(this.grid);
  }

  /** The shell, last of all: its front half tints what lies inside and behind. */
  drawShell(gl: WebGL2RenderingContext, renderer: MeshRenderer, alpha = 0.22): void {
    const shell = this.shell;
    if (shell) drawTranslucent(gl, alpha, () => renderer.draw(shell));
  }

  teardown(): void {
    this.shell?.dispose();
    this.grid?.dispose();
  }

  dispose(): void {
    this.teardown();
  }
}

/** A small ball marking a point, one mesh per colour. */
export class Marker {
  private mesh: GpuMesh | undefined;

  constructor(
    private readonly color: Color,
    private readonly size = 0.085,
  ) {}

  /** Makes its mesh (again after a lost context); returns itself, for `withResources`. */
  setup(gl: WebGL2RenderingContext): this {
    this.mesh = createGpuMesh(gl, createSphere(this.size, this.color, 12, 6));
    return this;
  }

  /** The ball at `at` (its size grows by `scale`). */
  draw(renderer: MeshRenderer, at: ReadonlyVec3, scale = 1): void {
    if (this.mesh) renderer.draw(this.mesh, IDENTITY, at, scale);
  }

  teardown(): void {
    this.mesh?.dispose();
  }

  dispose(): void {
    this.teardown();
  }
}

const IDENTITY: ReadonlyQuat = [0, 0, 0, 1];

/** The colours of the two points a sphere slide moves (labels: CSS `.handle-a`, `.handle-b`). */
export const HANDLE_COLORS: readonly [Color, Color] = [
  [0.93, 0.47, 0.09],
  [0.5, 0.28, 0.78],
];
/** The arc, the moving point and other highlights. */
export const HIGHLIGHT: Color = [0.85, 0.62, 0.05];
/** Axes of rotation drawn as arrows. */
export const AXIS_ARROW: Color = [0.22, 0.24, 0.3];

/** The direction d scaled by s, as a plain tuple (a point on the sphere of radius s). */
export function scaled(d: ArrayLike<number>, s: number): [number, number, number] {
  return [(d[0] as number) * s, (d[1] as number) * s, (d[2] as number) * s];
}
