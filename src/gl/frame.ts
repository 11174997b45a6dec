/**
 * Drawing on demand. A demo asks for a frame when something changed (`requestRender`); nothing runs
 * while nothing changes, nothing draws while the canvas is off screen, the drawing buffer follows the
 * canvas's size and devicePixelRatio, and a lost context is rebuilt on restore (as three.js and the
 * WebGL spec's own examples do: `preventDefault` on loss, every GL object made again on restore).
 */

export interface FrameInfo {
  /** Drawing-buffer size in device pixels. */
  readonly width: number;
  readonly height: number;
  /** requestAnimationFrame's timestamp, milliseconds. */
  readonly time: number;
}

export interface Scene {
  /** Makes every GL object the scene needs. Called once, then again after each context restore. */
  setup(gl: WebGL2RenderingContext): void;
  /** Draws one frame. May call `requestRender` to keep an animation going. */
  draw(gl: WebGL2RenderingContext, frame: FrameInfo): void;
  /** Frees the GL objects (on dispose, while the context is alive). */
  teardown?(gl: WebGL2RenderingContext): void;
}

export interface FrameLoopOptions {
  /** The most device pixels per CSS pixel to draw (SwiftShader budget). Default 2. */
  readonly maxPixelRatio?: number;
}

export class FrameLoop {
  /** Frames drawn so far: lets tests and benchmarks check that idle means no drawing. */
  framesDrawn = 0;
  private pending = false;
  private scheduled = 0;
  private visible = true;
  private lost = false;
  private disposed = false;
  private readonly maxPixelRatio: number;
  private readonly resizeObserver: ResizeObserver | undefined;
  private readonly intersectionObserver: IntersectionObserver | undefined;
  private pixelRatioQuery: MediaQueryList | undefined;

  constructor(
    readonly canvas: HTMLCanvasElement,
    readonly gl: WebGL2RenderingContext,
    private readonly scene: Scene,
    options: FrameLoopOptions = {},
  ) {
    this.maxPixelRatio = options.maxPixelRatio ?? 2;
    canvas.addEventListener('webglcontextlost', this.onLost);
    canvas.addEventListener('webglcontextrestored', this.onRestored);
    if (typeof ResizeObserver !== 'undefined') {
      this.resizeObserver = new ResizeObserver(() => this.requestRender());
      this.resizeObserver.observe(canvas);
    }
    if (typeof IntersectionObserver !== 'undefined') {
      this.intersectionObserver = new IntersectionObserver((entries) => {
        const entry = entries[entries.length - 1];
        if (!entry) return;
        this.visible = entry.isIntersecting;
        if (this.visible && this.pending) this.schedule();
      });
      this.intersectionObserver.observe(canvas);
    }
    this.watchPixelRatio();
    scene.setup(gl);
    this.requestRender();
  }

  /** Whether the context is lost right now (drawing resumes by itself on restore). */
  get isContextLost(): boolean {
    return this.lost;
  }

  /** Asks for one frame; several requests before it is drawn make one frame. */
  requestRender(): void {
    if (this.disposed) return;
    this.pending = true;
    if (this.visible && !this.lost) this.schedule();
  }

  /** Stops drawing, removes every listener and observer, and frees the scene's GL objects. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    cancelAnimationFrame(this.scheduled);
    this.canvas.removeEventListener('webglcontextlost', this.onLost);
    this.canvas.removeEventListener('webglcontextrestored', this.onRestored);
    this.resizeObserver?.disconnect();
    this.intersectionObserver?.disconnect();
    this.pixelRatioQuery?.removeEventListener('change', this.onPixelRatio);
    if (!this.lost) this.scene.teardown?.(this.gl);
  }

  private schedule(): void {
    if (this.scheduled) return;
    this.scheduled = requestAnimationFrame(this.render);
  }

  private readonly render = (time: number): void => {
    this.scheduled = 0;
    if (this.disposed || this.lost || !this.visible || !this.pending) return;
    this.pending = false;
    this.resize();
    const { drawingBufferWidth: width, drawingBufferHeight: height } = this.gl;
    this.gl.viewport(0, 0, width, height);
    this.scene.draw(this.gl, { width, height, time });
    this.framesDrawn++;
  };

  /** Matches the drawing buffer to the canvas's displayed size in device pixels. */
  private resize(): void {
    const ratio = Math.min(window.devicePixelRatio || 1, this.maxPixelRatio);
    const width = Math.max(1, Math.round(this.canvas.clientWidth * ratio));
    const height = Math.max(1, Math.round(this.canvas.clientHeight * ratio));
    if (this.canvas.width !== width || this.canvas.height !== height) {
      this.canvas.width = width;
      this.canvas.height = height;
    }
  }

  private watchPixelRatio(): void {
    if (typeof matchMedia === 'undefined') return;
    this.pixelRatioQuery?.removeEventListener('change', this.onPixelRatio);
    this.pixelRatioQuery = matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
    this.pixelRatioQuery.addEventListener('change', this.onPixelRatio);
  }

  private readonly onPixelRatio = (): void => {
    this.watchPixelRatio();
    this.requestRender();
  };

  private readonly onLost = (event: Event): void => {
    // Without preventDefault the browser never restores the context.
    event.preventDefault();
    this.lost = true;
    cancelAnimationFrame(this.scheduled);
    this.scheduled = 0;
    this.pending = true;
  };

  private readonly onRestored = (): void => {
    if (this.disposed) return;
    this.lost = false;
    // Every GL object died with the old context: make them all again.
    this.scene.setup(this.gl);
    this.requestRender();
  };
}
