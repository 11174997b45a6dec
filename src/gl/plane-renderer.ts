/**
 * Drawing the complex plane: what a `PlanePainter` built (grid, vectors, arcs, points) in one draw
 * call, and meshes turned by a complex number in the vertex shader (`shaders/complex-rotate.vert`,
 * the `u_rotor` uniform). Both blend premultiplied colour over what is there, with no depth test.
 */
import planeVertex from '../../shaders/plane.vert?raw';
import planeFragment from '../../shaders/plane.frag?raw';
import rotateVertex from '../../shaders/complex-rotate.vert?raw';
import type { GpuMesh } from './buffers';
import { FLOATS_PER_VERTEX, type PlanePainter } from './plane-painter';
import { viewUniform, type PlaneView } from './plane-view';
import { createProgram, uniformLocations } from './program';

export class PlaneRenderer {
  private readonly strokes: WebGLProgram;
  private readonly rotated: WebGLProgram;
  private readonly strokeUniforms: Map<string, WebGLUniformLocation>;
  private readonly rotatedUniforms: Map<string, WebGLUniformLocation>;
  private readonly vao: WebGLVertexArrayObject;
  private readonly buffer: WebGLBuffer;
  private capacity = 0;
  private readonly view = new Float32Array(4);

  constructor(private readonly gl: WebGL2RenderingContext) {
    this.strokes = createProgram(gl, {
      name: 'plane.vert + plane.frag',
      vertex: planeVertex,
      fragment: planeFragment,
    });
    this.rotated = createProgram(gl, {
      name: 'complex-rotate.vert + plane.frag',
      vertex: rotateVertex,
      fragment: planeFragment,
    });
    this.strokeUniforms = uniformLocations(gl, this.strokes);
    this.rotatedUniforms = uniformLocations(gl, this.rotated);
    this.buffer = gl.createBuffer();
    this.vao = gl.createVertexArray();
    gl.bindVertexArray(this.vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffer);
    const stride = FLOATS_PER_VERTEX * 4;
    const attribute = (name: string, size: number, offset: number) => {
      const location = gl.getAttribLocation(this.strokes, name);
      if (location < 0) return;
      gl.enableVertexAttribArray(location);
      gl.vertexAttribPointer(location, size, gl.FLOAT, false, stride, offset * 4);
    };
    attribute('a_position', 2, 0);
    attribute('a_local', 3, 2);
    attribute('a_color', 4, 5);
    gl.bindVertexArray(null);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
  }

  /** Clears to the plane's paper colour and sets the blending both kinds of drawing use. */
  begin(background: readonly [number, number, number]): void {
    const gl = this.gl;
    gl.clearColor(background[0], background[1], background[2], 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.disable(gl.DEPTH_TEST);
    gl.disable(gl.CULL_FACE);
    gl.enable(gl.BLEND);
    gl.blendFunc(gl.ONE, gl.ONE_MINUS_SRC_ALPHA);
  }

  /** Draws everything the painter holds. */
  drawPainter(painter: PlanePainter, view: PlaneView): void {
    const gl = this.gl;
    const count = painter.vertexCount;
    if (count === 0) return;
    gl.useProgram(this.strokes);
    gl.uniform4fv(this.strokeUniforms.get('u_view') ?? null, viewUniform(this.view, view));
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffer);
    const data = painter.vertices;
    if (data.length > this.capacity) {
      this.capacity = data.length * 2;
      gl.bufferData(gl.ARRAY_BUFFER, this.capacity * 4, gl.DYNAMIC_DRAW);
    }
    gl.bufferSubData(gl.ARRAY_BUFFER, 0, data);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
    gl.bindVertexArray(this.vao);
    gl.drawArrays(gl.TRIANGLES, 0, count);
    gl.bindVertexArray(null);
  }

  /**
   * Draws a flat mesh (its vertices in the plane, z = 0) multiplied by the complex number
   * `rotor` = [a, b] in the vertex shader, at the given opacity.
   */
  drawRotated(
    mesh: GpuMesh,
    rotor: readonly [number, number] | Float64Array,
    view: PlaneView,
    opacity = 1,
  ): void {
    const gl = this.gl;
    gl.useProgram(this.rotated);
    const u = (name: string) => this.rotatedUniforms.get(name) ?? null;
    gl.uniform4fv(u('u_view'), viewUniform(this.view, view));
    gl.uniform2f(u('u_rotor'), rotor[0] as number, rotor[1] as number);
    gl.uniform1f(u('u_opacity'), opacity);
    mesh.draw();
  }

  dispose(): void {
    const gl = this.gl;
    gl.deleteProgram(this.strokes);
    gl.deleteProgram(this.rotated);
    gl.deleteBuffer(this.buffer);
    gl.deleteVertexArray(this.vao);
  }
}
