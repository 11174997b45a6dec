/**
 * The GPU side of the exercise: the student's vertex shader built into a program (paired with the
 * site's fragment shader of the same GLSL version), drawn like MeshRenderer draws, and graded by
 * capturing gl_Position with transform feedback, one case (q, v) per draw. GLSL ES 1.00 shaders
 * run in the same WebGL2 context (WebGL2 accepts ES 1.00 too), and transform feedback captures
 * their gl_Position just the same.
 */
import type { ReadonlyMat4, ReadonlyQuat, ReadonlyVec3 } from 'gl-matrix';
import shade100 from '../../../shaders/shade-100.frag?raw';
import shade300 from '../../../shaders/shade.frag?raw';
import { ATTRIBUTES, contextGeneration, type GpuMesh } from '../../gl/buffers';
import { createProgram, ShaderError, uniformLocations } from '../../gl/program';
import type { Bilingual } from '../../ui/shell/bilingual';
import { explainCompilerMessage } from './compiler-messages';
import type { GradeCase } from './diagnosis';
import type { GlslVersion } from './glsl-check';

/** A problem to show in the editor: the driver's own words (never HTML), or the page's. */
export interface EditorProblem {
  /** 1-based line. */
  readonly line: number;
  readonly text: string | Bilingual;
  /** The driver's message as it came, kept beside the page's words for it. */
  readonly driver?: string;
}

export interface StudentProgram {
  readonly program: WebGLProgram;
  readonly version: GlslVersion;
  readonly uniforms: Map<string, WebGLUniformLocation>;
}

export type BuildResult =
  | { readonly ok: true; readonly shader: StudentProgram }
  | { readonly ok: false; readonly problems: readonly EditorProblem[] };

/**
 * The driver's log as problems at their lines ("ERROR: 0:12: …"), the rest at line 1. The vertex
 * shader's common messages are in the page's words, at the line the mistake most likely is
 * (compiler-messages.ts), with the driver's message beside them.
 */
export function logProblems(error: ShaderError, source: string): EditorProblem[] {
  const lineCount = source.split('\n').length;
  const problems: EditorProblem[] = [];
  for (const entry of error.log.split('\n').map((l) => l.trim())) {
    if (entry === '' || entry === '\0') continue;
    const match = /^(?:ERROR|WARNING):\s*\d+:(\d+):\s*(.*)$/i.exec(entry);
    const reported = match ? Number(match[1]) : 1;
    const line = reported >= 1 && reported <= lineCount ? reported : 1;
    if (error.stage === 'fragment') {
      problems.push({ line, text: `(fragment shader) ${entry}` });
      continue;
    }
    const message = match?.[2] ?? entry;
    const explained =
      error.stage === 'vertex' ? explainCompilerMessage(message, line, source) : null;
    problems.push(
      explained
        ? { line: explained.line, text: explained.text, driver: entry }
        : { line, text: message },
    );
  }
  if (problems.length === 0)
    problems.push({
      line: 1,
      text:
        error.stage === 'link'
          ? {
              pt: 'O programa não pôde ser ligado (link), e o driver não disse por quê. Confira se v_normal e v_color são escritos.',
              en: 'The program failed to link and the driver did not say why. Check that v_normal and v_color are written.',
            }
          : { pt: 'O shader não compilou.', en: 'The shader did not compile.' },
    });
  return problems;
}

/** Compiles and links the student's shader, with gl_Position captured for grading. */
export function buildStudentProgram(
  gl: WebGL2RenderingContext,
  source: string,
  version: GlslVersion,
): BuildResult {
  try {
    const program = createProgram(gl, {
      name: 'exercise.vert',
      vertex: source,
      fragment: version === '300 es' ? shade300 : shade100,
      feedbackVaryings: ['gl_Position'],
      includes: false,
    });
    return { ok: true, shader: { program, version, uniforms: uniformLocations(gl, program) } };
  } catch (error) {
    if (error instanceof ShaderError) return { ok: false, problems: logProblems(error, source) };
    return { ok: false, problems: [{ line: 1, text: String((error as Error).message) }] };
  }
}

const IDENTITY: ReadonlyMat4 = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
const LIGHT_LENGTH = Math.hypot(0.55, 0.3, 0.78);
const LIGHT = [0.55 / LIGHT_LENGTH, 0.3 / LIGHT_LENGTH, 0.78 / LIGHT_LENGTH] as const;

/** Draws meshes through the student's program, with the uniforms MeshRenderer sets. */
export function drawWithStudent(
  gl: WebGL2RenderingContext,
  shader: StudentProgram,
  viewProjection: ReadonlyMat4,
  items: readonly {
    mesh: GpuMesh;
    rotation: ReadonlyQuat;
    translation: ReadonlyVec3;
    scale: number;
  }[],
): void {
  const u = (name: string) => shader.uniforms.get(name) ?? null;
  gl.useProgram(shader.program);
  gl.enable(gl.DEPTH_TEST);
  gl.enable(gl.CULL_FACE);
  gl.uniformMatrix4fv(u('u_viewProjection'), false, viewProjection as Float32Array);
  gl.uniform3f(u('u_lightDirection'), LIGHT[0], LIGHT[1], LIGHT[2]);
  gl.uniform1f(u('u_ambient'), 0.42);
  for (const { mesh, rotation, translation, scale } of items) {
    gl.uniform4f(u('u_rotation'), rotation[0], rotation[1], rotation[2], rotation[3]);
    gl.uniform3f(u('u_translation'), translation[0], translation[1], translation[2]);
    gl.uniform1f(u('u_scale'), scale);
    mesh.draw();
  }
}

/** How often a grading run's fence is polled (ms), and how long before the read just waits. */
const POLL_MS = 4;
const POLL_LIMIT_MS = 3000;

/**
 * Runs the shader on every case: u_rotation = q, a_position = v, the camera the identity, no
 * translation, scale 1, so gl_Position should be (q v q⁻¹, 1). Resolves to gl_Position per case,
 * or to null when the context was lost before the outputs could be read.
 *
 * The draws are sent at once; the outputs are read back once a fence says the GPU is done with
 * them, polled from timers. Reading straight after the draws (getBufferSubData) blocked the main
 * thread, and so the editor's typing, for 40–70 ms per check on SwiftShader.
 */
export async function runCases(
  gl: WebGL2RenderingContext,
  shader: StudentProgram,
  cases: readonly GradeCase[],
): Promise<number[][] | null> {
  const u = (name: string) => shader.uniforms.get(name) ?? null;
  const vao = gl.createVertexArray();
  const positions = gl.createBuffer();
  const output = gl.createBuffer();
  const feedback = gl.createTransformFeedback();
  const got = new Float32Array(cases.length * 4).fill(NaN);
  // A loss (even one already restored) while waiting kills these objects: skip the read and the
  // deletes then, which would only make the browser warn.
  const born = contextGeneration(gl);
  const alive = () => !gl.isContextLost() && contextGeneration(gl) === born;
  let fence: WebGLSync | null = null;
  try {
    gl.bindVertexArray(vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, positions);
    gl.bufferData(gl.ARRAY_BUFFER, Float32Array.from(cases.flatMap((c) => c.v)), gl.STATIC_DRAW);
    gl.enableVertexAttribArray(ATTRIBUTES.a_position);
    gl.vertexAttribPointer(ATTRIBUTES.a_position, 3, gl.FLOAT, false, 0, 0);
    gl.disableVertexAttribArray(ATTRIBUTES.a_normal);
    gl.disableVertexAttribArray(ATTRIBUTES.a_color);
    gl.vertexAttrib3f(ATTRIBUTES.a_normal, 0, 0, 1);
    gl.vertexAttrib3f(ATTRIBUTES.a_color, 1, 1, 1);
    gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, output);
    gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, got.byteLength, gl.STREAM_READ);
    gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, null);
    gl.useProgram(shader.program);
    gl.uniformMatrix4fv(u('u_viewProjection'), false, IDENTITY as Float32Array);
    gl.uniform3f(u('u_translation'), 0, 0, 0);
    gl.uniform1f(u('u_scale'), 1);
    gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, feedback);
    gl.enable(gl.RASTERIZER_DISCARD);
    cases.forEach((c, i) => {
      gl.uniform4f(u('u_rotation'), c.q[0], c.q[1], c.q[2], c.q[3]);
      gl.bindBufferRange(gl.TRANSFORM_FEEDBACK_BUFFER, 0, output, i * 16, 16);
      gl.beginTransformFeedback(gl.POINTS);
      gl.drawArrays(gl.POINTS, i, 1);
      gl.endTransformFeedback();
    });
    gl.disable(gl.RASTERIZER_DISCARD);
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, null);
    gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
    gl.bindVertexArray(null);
    fence = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    gl.flush();
    if (!(await fenceDone(gl, fence, alive))) return null;
    gl.bindBuffer(gl.COPY_READ_BUFFER, output);
    gl.getBufferSubData(gl.COPY_READ_BUFFER, 0, got);
    gl.bindBuffer(gl.COPY_READ_BUFFER, null);
  } finally {
    if (alive()) {
      gl.disable(gl.RASTERIZER_DISCARD);
      gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
      gl.bindVertexArray(null);
      gl.deleteSync(fence);
      gl.deleteVertexArray(vao);
      gl.deleteBuffer(positions);
      gl.deleteBuffer(output);
      gl.deleteTransformFeedback(feedback);
    }
  }
  return cases.map((_, i) => Array.from(got.subarray(i * 4, i * 4 + 4)));
}

/**
 * Waits, without blocking, until the GPU has passed `fence`: true then (or when there is no fence,
 * or after POLL_LIMIT_MS, where reading simply waits), false when the context was lost meanwhile
 * (`alive` says no) or the fence failed. WebGL updates a fence's status only between tasks, hence
 * the timers.
 */
async function fenceDone(
  gl: WebGL2RenderingContext,
  fence: WebGLSync | null,
  alive: () => boolean,
): Promise<boolean> {
  const start = performance.now();
  for (;;) {
    if (!alive()) return false;
    if (!fence || performance.now() - start > POLL_LIMIT_MS) return true;
    const status = gl.clientWaitSync(fence, 0, 0);
    if (status === gl.WAIT_FAILED) return false;
    if (status !== gl.TIMEOUT_EXPIRED) return true;
    await new Promise((done) => setTimeout(done, POLL_MS));
  }
}
