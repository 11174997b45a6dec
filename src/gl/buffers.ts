/**
 * Buffers and vertex arrays for the lesson's meshes. Every program binds the same attribute
 * locations (`ATTRIBUTES`), so one vertex array serves any of them.
 */
import type { Mesh } from './geometry/mesh';

/** The attribute locations every program of the lesson uses. */
export const ATTRIBUTES = { a_position: 0, a_normal: 1, a_color: 2 } as const;

/** A buffer filled once with data. */
export function createBuffer(
  gl: WebGL2RenderingContext,
  data: BufferSource,
  target: number = gl.ARRAY_BUFFER,
  usage: number = gl.STATIC_DRAW,
): WebGLBuffer {
  const buffer = gl.createBuffer();
  gl.bindBuffer(target, buffer);
  gl.bufferData(target, data, usage);
  gl.bindBuffer(target, null);
  return buffer;
}

/** How many times each context has been lost so far (counted from the first mesh made in it). */
const losses = new WeakMap<WebGL2RenderingContext, { count: number }>();

/**
 * The context's loss count, a generation: GL objects made in one generation died with it, and
 * deleting them in the next one only makes the browser warn that they belong to another context.
 */
function generation(gl: WebGL2RenderingContext): { count: number } {
  let counter = losses.get(gl);
  if (!counter) {
    const made = { count: 0 };
    counter = made;
    losses.set(gl, made);
    gl.canvas?.addEventListener?.('webglcontextlost', () => made.count++);
  }
  return counter;
}

/** How many times `gl` has been lost so far: objects made before a loss must not be used after. */
export function contextGeneration(gl: WebGL2RenderingContext): number {
  return generation(gl).count;
}

/** A mesh on the GPU: its vertex array, how to draw it, and how to free it. */
export interface GpuMesh {
  readonly vao: WebGLVertexArrayObject;
  readonly count: number;
  readonly mode: number;
  readonly indexType: number;
  draw(): void;
  dispose(): void;
}

/** Uploads a mesh: one buffer per attribute, an index buffer, and the vertex array tying them. */
export function createGpuMesh(gl: WebGL2RenderingContext, mesh: Mesh): GpuMesh {
  const counter = generation(gl);
  const born = counter.count;
  const vao = gl.createVertexArray();
  gl.bindVertexArray(vao);
  const buffers: WebGLBuffer[] = [];
  const attribute = (location: number, data: Float32Array<ArrayBuffer>) => {
    const buffer = createBuffer(gl, data);
    buffers.push(buffer);
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.enableVertexAttribArray(location);
    gl.vertexAttribPointer(location, 3, gl.FLOAT, false, 0, 0);
  };
  attribute(ATTRIBUTES.a_position, mesh.positions);
  attribute(ATTRIBUTES.a_normal, mesh.normals);
  attribute(ATTRIBUTES.a_color, mesh.colors);
  const indices = gl.createBuffer();
  buffers.push(indices);
  gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, indices);
  gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, mesh.indices, gl.STATIC_DRAW);
  gl.bindVertexArray(null);
  gl.bindBuffer(gl.ARRAY_BUFFER, null);
  gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, null);

  const mode = mesh.mode === 'lines' ? gl.LINES : gl.TRIANGLES;
  const indexType = mesh.indices instanceof Uint32Array ? gl.UNSIGNED_INT : gl.UNSIGNED_SHORT;
  const count = mesh.indices.length;
  return {
    vao,
    count,
    mode,
    indexType,
    draw() {
      gl.bindVertexArray(vao);
      gl.drawElements(mode, count, indexType, 0);
      gl.bindVertexArray(null);
    },
    dispose() {
      // Made before the context was lost (a scene rebuilding after a restore): already gone.
      if (counter.count !== born) return;
      gl.deleteVertexArray(vao);
      for (const buffer of buffers) gl.deleteBuffer(buffer);
    },
  };
}
