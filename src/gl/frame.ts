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
  /** Drawing-buffer pixels per CSS pixel: devicePixelRatio, capped by the loop's maxPixelRatio. */
  readonly pixelRatio: number;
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

/** SwiftShader's budget: at most 2 device pixels per CSS pixel. */
export const DEFAULT_MAX_PIXEL_RATIO = 2;

export interface FrameLoopOptions {
  /** The most device pixels per CSS pixel to draw (SwiftShader budget). Default 2. */
  readonly maxPixelRatio?: number;
}

/**
 * The canvas must get its size from CSS (a width and a height, or a width and an aspect-ratio): the
 * drawing buffer follows the displayed size, so a canvas sized only by its buffer would grow.
 */
export class FrameLoop {
  /** Frames drawn so far: lets tests and benchmarks check that idle means no drawing. */
  framesDrawn = 0;
  private pending = false;
  private scheduled = 0;
  private visible = true;
  private lost = false;
  private disposed = false;
  /**
   * Whether the canvas's device-pixel size is known. When it cannot be worked out at the start (not
   * laid out yet), the first frame waits for the ResizeObserver's first report: drawn from
   * clientWidth/Height, the buffer can be a pixel off the snapped size, and reallocating a buffer
   * already drawn into blocks for 50–180 ms on SwiftShader.
   */
  private sized: boolean;
  private readonly maxPixelRatio: number;
  private readonly resizeObserver: ResizeObserver | undefined;
  private readonly intersectionObserver: IntersectionObserver | undefined;
  private pixelRatioQuery: MediaQueryList | undefined;
  /** The displayed size in device pixels, from the ResizeObserver when it reports it exactly. */
  private devicePixels: { width: number; height: number } | null = null;

  constructor(
    readonly canvas: HTMLCanvasElement,
    readonly gl: WebGL2RenderingContext,
    private readonly scene: Scene,
    options: FrameLoopOptions = {},
  ) {
    this.maxPixelRatio = options.maxPixelRatio ?? DEFAULT_MAX_PIXEL_RATIO;
    // Known now, the first frame can come with the page's first paint instead of a frame later.
    this.devicePixels = snappedDevicePixels(canvas);
    this.sized = this.devicePixels !== null || typeof ResizeObserver === 'undefined';
    canvas.addEventListener('webglcontextlost', this.onLost);
    canvas.addEventListener('webglcontextrestored', this.onRestored);
    if (typeof ResizeObserver !== 'undefined') {
      this.resizeObserver = new ResizeObserver((entries) => {
        const box = entries[entries.length - 1]?.devicePixelContentBoxSize?.[0];
        this.devicePixels = box ? { width: box.inlineSize, height: box.blockSize } : null;
        this.sized = true;
        this.requestRender();
      });
      try {
        this.resizeObserver.observe(canvas, { box: 'device-pixel-content-box' });
      } catch {
        this.resizeObserver.observe(canvas);
      }
    }
    if (typeof IntersectionObserver !== 'undefined') {
      this.intersectionObserver = new IntersectionObserver((entries) => {
        const entry = entries[entries.length - 1];
        if (!entry) return;
        this.visible = entry.isIntersecting;
        if (this.visible && this.pending && this.sized) this.schedule();
      });
      this.intersectionObserver.observe(canvas);
    }
    this.watchPixelRatio();
    if (gl.isContextLost()) {
      // Lost before we listened: the loss event is gone, so wait for a restore that may come.
      this.lost = true;
      this.pending = true;
      return;
    }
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
    if (this.visible && !this.lost && this.sized) this.schedule();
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
    const pixelRatio = bufferPixelRatio(this.maxPixelRatio);
    this.scene.draw(this.gl, { width, height, pixelRatio, time });
    this.framesDrawn++;
  };

  /** Matches the drawing buffer to the canvas's displayed size in device pixels. */
  private resize(): void {
    const { width, height } = drawingBufferSize(this.canvas, this.maxPixelRatio, this.devicePixels);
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
    // Every GL object died with the old context: make them all again, then draw.
    this.scene.setup(this.gl);
    this.lost = false;
    this.requestRender();
  };
}

/** Drawing-buffer pixels per CSS pixel: the device's ratio, at most `maxPixelRatio`. */
export function bufferPixelRatio(maxPixelRatio = DEFAULT_MAX_PIXEL_RATIO): number {
  return Math.min(window.devicePixelRatio || 1, maxPixelRatio);
}

/**
 * The drawing-buffer size for the canvas's displayed size: its exact device pixels when the browser
 * reports them (sharp at fractional ratios), scaled down to the cap; otherwise the CSS size times
 * the ratio.
 */
export function drawingBufferSize(
  canvas: HTMLCanvasElement,
  maxPixelRatio = DEFAULT_MAX_PIXEL_RATIO,
  devicePixels: { readonly width: number; readonly height: number } | null = null,
): { width: number; height: number } {
  const dpr = window.devicePixelRatio || 1;
  const ratio = bufferPixelRatio(maxPixelRatio);
  const cssWidth = canvas.clientWidth,
    cssHeight = canvas.clientHeight;
  // Trust the reported device pixels only when they agree with CSS size × ratio (emulated ratios
  // in test browsers do not always reach them).
  const exact =
    devicePixels && Math.abs(devicePixels.width - cssWidth * dpr) <= 1 ? devicePixels : null;
  return {
    width: Math.max(1, Math.round(exact ? (exact.width * ratio) / dpr : cssWidth * ratio)),
    height: Math.max(1, Math.round(exact ? (exact.height * ratio) / dpr : cssHeight * ratio)),
  };
}

/**
 * The canvas's content box in device pixels, snapped as the browser snaps it (what a
 * ResizeObserver's devicePixelContentBoxSize reports), or null when it is not laid out.
 */
export function snappedDevicePixels(
  canvas: HTMLCanvasElement,
): { width: number; height: number } | null {
  if (typeof getComputedStyle !== 'function' || canvas.clientWidth === 0) return null;
  if (canvas.clientHeight === 0) return null;
  const rect = canvas.getBoundingClientRect();
  const style = getComputedStyle(canvas);
  const px = (value: string) => parseFloat(value) || 0;
  const dpr = window.devicePixelRatio || 1;
  const left = rect.left + px(style.borderLeftWidth) + px(style.paddingLeft);
  const right = rect.right - px(style.borderRightWidth) - px(style.paddingRight);
  const top = rect.top + px(style.borderTopWidth) + px(style.paddingTop);
  const bottom = rect.bottom - px(style.borderBottomWidth) - px(style.paddingBottom);
  return {
    width: Math.round(right * dpr) - Math.round(left * dpr),
    height: Math.round(bottom * dpr) - Math.round(top * dpr),
  };
}
