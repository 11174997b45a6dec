/**
 * The lesson's one way of drawing a mesh: through the quaternion vertex shader
 * (`shaders/quat-rotate.vert`), lit by `shaders/shade.frag`. A demo sets the camera once per frame
 * and then draws each mesh with its own rotation quaternion, position and scale.
 */
import type { ReadonlyMat4, ReadonlyQuat, ReadonlyVec3 } from 'gl-matrix';
import { mat3, mat4 } from 'gl-matrix';
import quatVertex from '../../shaders/quat-rotate.vert?raw';
import matrixVertex from '../../shaders/matrix-rotate.vert?raw';
import shadeFragment from '../../shaders/shade.frag?raw';
import type { GpuMesh } from './buffers';
import { createProgram, uniformLocations } from './program';

export interface Light {
  /** Toward the light, world space; normalized when set. */
  direction: ReadonlyVec3;
  /** 0..1: 1 draws flat colours (pixel tests), lower values shade faces turned away. */
  ambient: number;
}

// From above, in front and to the right of the lesson's usual camera, so the faces in view are lit.
const DEFAULT_LIGHT: Light = { direction: [0.55, 0.3, 0.78], ambient: 0.42 };

const IDENTITY_QUAT: ReadonlyQuat = [0, 0, 0, 1];
const ORIGIN: ReadonlyVec3 = [0, 0, 0];

/** Draws meshes rotated by quaternions (or, for comparison, by matrices). */
export class MeshRenderer {
  private readonly program: WebGLProgram;
  private readonly uniforms: Map<string, WebGLUniformLocation>;
  private readonly model = new Float32Array(16);
  private readonly normalMatrix = new Float32Array(9);
  private readonly quatAsArray = new Float32Array(4);
  private light: Light = DEFAULT_LIGHT;

  /**
   * @param route 'quaternion' (the lesson's shader) or 'matrix' (the same transform as a mat4, for
   * the render-parity test, the benchmark and the quaternion-to-matrix slide).
   */
  constructor(
    private readonly gl: WebGL2RenderingContext,
    readonly route: 'quaternion' | 'matrix' = 'quaternion',
  ) {
    this.program = createProgram(gl, {
      name:
        route === 'quaternion'
          ? 'quat-rotate.vert + shade.frag'
          : 'matrix-rotate.vert + shade.frag',
      vertex: route === 'quaternion' ? quatVertex : matrixVertex,
      fragment: shadeFragment,
    });
    this.uniforms = uniformLocations(gl, this.program);
  }

  /** Starts drawing with this camera (a view-projection matrix) and light. */
  begin(viewProjection: ReadonlyMat4, light: Partial<Light> = {}): void {
    const gl = this.gl;
    this.light = { ...DEFAULT_LIGHT, ...light };
    gl.useProgram(this.program);
    gl.enable(gl.DEPTH_TEST);
    gl.enable(gl.CULL_FACE);
    gl.uniformMatrix4fv(this.location('u_viewProjection'), false, viewProjection as Float32Array);
    const direction = this.light.direction;
    const x = direction[0],
      y = direction[1],
      z = direction[2];
    const length = Math.hypot(x, y, z) || 1;
    gl.uniform3f(this.location('u_lightDirection'), x / length, y / length, z / length);
    gl.uniform1f(this.location('u_ambient'), this.light.ambient);
  }

  /** Draws a mesh turned by the unit quaternion `rotation`, scaled, then moved to `translation`. */
  draw(
    mesh: GpuMesh,
    rotation: ReadonlyQuat = IDENTITY_QUAT,
    translation: ReadonlyVec3 = ORIGIN,
    scale = 1,
  ): void {
    const gl = this.gl;
    if (this.route === 'quaternion') {
      this.quatAsArray.set(rotation as ArrayLike<number>);
      gl.uniform4fv(this.location('u_rotation'), this.quatAsArray);
      gl.uniform3f(this.location('u_translation'), translation[0], translation[1], translation[2]);
      gl.uniform1f(this.location('u_scale'), scale);
    } else {
      mat4.fromRotationTranslationScale(this.model, rotation, translation, [scale, scale, scale]);
      this.uploadModel();
    }
    this.submit(mesh);
  }

  /**
   * Draws a mesh transformed by any 4×4 matrix (matrix route only): a sheared, scaled or reflected
   * one too, which is how the lesson shows a matrix that is not a rotation.
   */
  drawWithMatrix(mesh: GpuMesh, model: ReadonlyMat4): void {
    if (this.route !== 'matrix') throw new Error('drawWithMatrix needs the matrix route.');
    this.model.set(model as ArrayLike<number>);
    this.uploadModel();
    // A reflection (det < 0) turns the faces' winding around: cull the other side.
    const gl = this.gl;
    gl.frontFace(mat4.determinant(this.model) < 0 ? gl.CW : gl.CCW);
    this.submit(mesh);
    gl.frontFace(gl.CCW);
  }

  private uploadModel(): void {
    const gl = this.gl;
    gl.uniformMatrix4fv(this.location('u_model'), false, this.model);
    // The inverse transpose; a singular matrix has none, and its 3×3 serves (nothing is lit right).
    if (!mat3.normalFromMat4(this.normalMatrix, this.model))
      mat3.fromMat4(this.normalMatrix, this.model);
    gl.uniformMatrix3fv(this.location('u_normalMatrix'), false, this.normalMatrix);
  }

  private submit(mesh: GpuMesh): void {
    const gl = this.gl;
    // Lines have no faces to cull and no normals to light: draw them in their flat colour.
    if (mesh.mode === gl.LINES) gl.uniform1f(this.location('u_ambient'), 1);
    mesh.draw();
    if (mesh.mode === gl.LINES) gl.uniform1f(this.location('u_ambient'), this.light.ambient);
  }

  dispose(): void {
    this.gl.deleteProgram(this.program);
  }

  private location(name: string): WebGLUniformLocation | null {
    return this.uniforms.get(name) ?? null;
  }
}

/** lookAtPerspective's vertical field of view unless told otherwise: every stage's. */
export const FIELD_OF_VIEW = Math.PI / 5;

/**
 * A perspective camera looking from `eye` at `target` (Z up by default, as in the lesson's scenes),
 * written into `out` as one view-projection matrix.
 */
export function lookAtPerspective(
  out: mat4,
  eye: ReadonlyVec3,
  target: ReadonlyVec3,
  aspect: number,
  {
    fieldOfViewInRadians = FIELD_OF_VIEW,
    near = 0.1,
    far = 100,
    up = [0, 0, 1] as ReadonlyVec3,
  } = {},
): mat4 {
  const projection = mat4.perspective(mat4.create(), fieldOfViewInRadians, aspect, near, far);
  const view = mat4.lookAt(mat4.create(), eye, target, up);
  return mat4.multiply(out, projection, view);
}
