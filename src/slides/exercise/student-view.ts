/**
 * The student's shader on screen, in a WebGL2 context of its own (a canvas apart from the
 * reference's), so a shader that hangs the GPU loses only this context. It keeps the last shader
 * that compiled and linked: a new source replaces it only when it builds. A lost context is
 * reported; a loss right after a new shader went live blames that shader, which is set aside
 * until the student edits, and the one before it comes back. When the browser does not give the
 * context back by itself, the view starts over on a fresh canvas.
 */
import type { ReadonlyMat4, ReadonlyQuat } from 'gl-matrix';
import { createGpuMesh, type GpuMesh } from '../../gl/buffers';
import { createContext, releaseContext } from '../../gl/context';
import { FrameLoop } from '../../gl/frame';
import { createAirplane, createAxisLines, createCube, type Mesh } from '../../gl/geometry';
import { MeshRenderer } from '../../gl/renderer';
import { h } from '../../ui/shell/dom';
import type { GradeCase } from './diagnosis';
import type { GlslVersion } from './glsl-check';
import {
  buildStudentProgram,
  drawWithStudent,
  runCases,
  type BuildResult,
  type StudentProgram,
} from './grader';
import { clearStage } from '../../ui/scene/stage';

/** A loss this soon after a shader went live is taken to be that shader's doing. */
const BLAME_MS = 4000;
/** How long to wait for the browser to restore a lost context before starting over. */
const RESTORE_WAIT_MS = 1500;

export interface StudentScene {
  readonly viewProjection: ReadonlyMat4;
  readonly model: 'airplane' | 'cube';
  /** Sent as u_rotation as it is: not normalized (the shader's job). */
  readonly rotation: ReadonlyQuat;
  readonly scale: Record<'airplane' | 'cube', number>;
}

export interface StudentViewEvents {
  /** The context was lost; `blamed` when the shader just made live is taken to have caused it. */
  onLost(blamed: boolean): void;
  /** Drawing again, with this source (the blamed one's predecessor after a blame). */
  onRecovered(source: string | null): void;
}

interface LiveSource {
  readonly source: string;
  readonly version: GlslVersion;
}

export class StudentView {
  readonly element: HTMLElement;
  canvas: HTMLCanvasElement;
  private gl: WebGL2RenderingContext | null = null;
  private loop: FrameLoop | null = null;
  private shader: StudentProgram | null = null;
  private siteRenderer: MeshRenderer | null = null;
  private meshes: Record<'airplane' | 'cube' | 'axes', GpuMesh> | null = null;
  private live: LiveSource | null = null;
  private previous: LiveSource | null = null;
  private liveSince = 0;
  private restoreTimer = 0;
  private disposed = false;
  /** Sources set aside because the context was lost while they ran. */
  readonly hung = new Set<string>();
  private readonly geometry: Record<'airplane' | 'cube' | 'axes', Mesh> = {
    airplane: createAirplane(),
    cube: createCube(1),
    axes: createAxisLines(1.6),
  };

  constructor(
    private readonly scene: () => StudentScene,
    private readonly events: StudentViewEvents,
  ) {
    this.canvas = this.makeCanvas();
    this.element = h('div', { className: 'stage-frame student-frame' }, this.canvas);
    this.start();
  }

  /** Whether WebGL2 could be had for this view. */
  get available(): boolean {
    return this.gl !== null;
  }

  /** The source drawing now, or null (nothing has built yet). */
  get liveSource(): string | null {
    return this.live?.source ?? null;
  }

  /**
   * Builds `source`; on success it becomes the one drawn (the old program is freed), on failure the
   * old one stays. Returns the result.
   */
  install(source: string, version: GlslVersion): BuildResult {
    const gl = this.gl;
    if (!gl || gl.isContextLost())
      return {
        ok: false,
        problems: [
          {
            line: 1,
            text: {
              pt: 'O contexto WebGL do seu shader está perdido; espere ele voltar.',
              en: 'Your shader’s WebGL context is lost; wait for it to come back.',
            },
          },
        ],
      };
    const result = buildStudentProgram(gl, source, version);
    if (!result.ok) return result;
    if (this.shader) gl.deleteProgram(this.shader.program);
    this.shader = result.shader;
    if (this.live?.source !== source) {
      this.previous = this.live;
      this.live = { source, version };
      this.liveSince = performance.now();
    }
    this.requestRender();
    return result;
  }

  /**
   * gl_Position of the live shader for each case, or null when there is none to run (or the
   * context was lost before the outputs came back).
   */
  async grade(cases: readonly GradeCase[]): Promise<number[][] | null> {
    const gl = this.gl;
    if (!gl || !this.shader || gl.isContextLost()) return null;
    return runCases(gl, this.shader, cases);
  }

  requestRender(): void {
    this.loop?.requestRender();
  }

  dispose(): void {
    this.disposed = true;
    window.clearTimeout(this.restoreTimer);
    this.stop();
  }

  private makeCanvas(): HTMLCanvasElement {
    const canvas = h('canvas', { className: 'student-canvas', role: 'img' });
    canvas.addEventListener('webglcontextlost', this.onLost);
    canvas.addEventListener('webglcontextrestored', this.onRestored);
    return canvas;
  }

  private start(): void {
    const gl = createContext(this.canvas);
    this.gl = gl;
    if (!gl) return;
    this.loop = new FrameLoop(this.canvas, gl, {
      setup: (context) => this.setup(context),
      draw: (context) => this.draw(context),
      teardown: (context) => this.teardown(context),
    });
  }

  private stop(): void {
    this.loop?.dispose();
    this.loop = null;
    const gl = this.gl;
    if (gl) releaseContext(gl);
    this.gl = null;
  }

  private setup(gl: WebGL2RenderingContext): void {
    this.siteRenderer = new MeshRenderer(gl);
    this.meshes = {
      airplane: createGpuMesh(gl, this.geometry.airplane),
      cube: createGpuMesh(gl, this.geometry.cube),
      axes: createGpuMesh(gl, this.geometry.axes),
    };
    this.shader = null;
    const live = this.live;
    if (live) {
      const result = buildStudentProgram(gl, live.source, live.version);
      this.shader = result.ok ? result.shader : null;
    }
  }

  private teardown(gl: WebGL2RenderingContext): void {
    this.siteRenderer?.dispose();
    if (this.meshes) for (const mesh of Object.values(this.meshes)) mesh.dispose();
    if (this.shader) gl.deleteProgram(this.shader.program);
    this.meshes = null;
    this.shader = null;
  }

  private draw(gl: WebGL2RenderingContext): void {
    clearStage(gl);
    const meshes = this.meshes;
    if (!meshes || !this.siteRenderer) return;
    const scene = this.scene();
    // The world's axes through the site's own shader, as in the reference view.
    this.siteRenderer.begin(scene.viewProjection, { ambient: 0.6 });
    this.siteRenderer.draw(meshes.axes);
    if (!this.shader) return;
    drawWithStudent(gl, this.shader, scene.viewProjection, [
      {
        mesh: meshes[scene.model],
        rotation: scene.rotation,
        translation: [0, 0, 0],
        scale: scene.scale[scene.model],
      },
    ]);
  }

  private readonly onLost = (): void => {
    // FrameLoop (listening too) keeps the context restorable with preventDefault.
    const blamed = this.live !== null && performance.now() - this.liveSince < BLAME_MS;
    if (blamed && this.live) {
      this.hung.add(this.live.source);
      this.live = this.previous;
      this.previous = null;
    }
    this.shader = null;
    this.events.onLost(blamed);
    window.clearTimeout(this.restoreTimer);
    this.restoreTimer = window.setTimeout(() => this.restart(), RESTORE_WAIT_MS);
  };

  private readonly onRestored = (): void => {
    window.clearTimeout(this.restoreTimer);
    if (this.disposed) return;
    this.liveSince = 0;
    this.events.onRecovered(this.live?.source ?? null);
  };

  /** The browser kept the context lost: a new canvas, a new context, the same sources. */
  private restart(): void {
    if (this.disposed) return;
    const old = this.canvas;
    old.removeEventListener('webglcontextlost', this.onLost);
    old.removeEventListener('webglcontextrestored', this.onRestored);
    this.loop?.dispose();
    this.loop = null;
    this.gl = null;
    this.canvas = this.makeCanvas();
    for (const name of ['aria-label', 'aria-describedby'])
      if (old.hasAttribute(name)) this.canvas.setAttribute(name, old.getAttribute(name) as string);
    old.replaceWith(this.canvas);
    this.liveSince = 0;
    this.start();
    this.events.onRecovered(this.gl ? (this.live?.source ?? null) : null);
  }
}
