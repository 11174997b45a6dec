/**
 * The complex plane the Part II slides share: grid, the Re and Im axes, the unit circle, and points
 * the reader moves, drawn with WebGL2 (strokes with smooth edges, and meshes turned by a complex
 * number in the vertex shader). Each slide adds what it draws and the points it offers.
 *
 * The points are real buttons over the canvas: they take focus, the arrow keys move them (Shift for
 * fine steps), and pointers of any kind (mouse, touch, pen) drag them; a press anywhere on the plane
 * takes the nearest point there. The slide owns the values: the widget asks it to `move` a point and
 * redraws when told.
 *
 * For tests and for anyone placing things over the plane, the frame carries the mapping as data
 * attributes: `data-pixels-per-unit` (CSS pixels per unit) and `data-origin-x`/`data-origin-y`
 * (where 0 is, in CSS pixels from the canvas's top-left corner; y grows downward on screen).
 */
import { createContext, releaseContext, showNoWebGL } from '../../gl/context';
import { FrameLoop } from '../../gl/frame';
import { PlanePainter, type Rgba } from '../../gl/plane-painter';
import { PlaneRenderer } from '../../gl/plane-renderer';
import {
  canvasToPlane,
  fitView,
  fitZoom,
  gridSteps,
  planeToCanvas,
  snapDrag,
  visibleBounds,
  type PlaneView,
} from '../../gl/plane-view';
import { formatComplex, type Complex } from '../format/complex-text';
import { h, uid } from '../shell/dom';
import { formatNumber } from '../format/format';
import { getLanguage, onPreferencesChange } from '../shell/preferences';
import { t, type Bilingual } from '../shell/strings';
import { STAGE_PAPER } from '../scene/stage';

export type { Complex };

/** The plane's colours, one per role, the same on the canvas and in the readouts. */
export const TONES = {
  z: '#1f5fbf',
  w: '#b0306a',
  sum: '#6b46c1',
  product: '#18794e',
  cos: '#c2410c',
  sin: '#0f766e',
  shape: '#2e6fdf',
} as const;

/** A CSS hex colour as GL's 0..1 components (for meshes). */
export function rgb(hex: string): [number, number, number] {
  const [r, g, b] = rgba(hex);
  return [r, g, b];
}

/** A CSS hex colour as GL's 0..1 components, with an opacity. */
export function rgba(hex: string, alpha = 1): Rgba {
  const n = Number.parseInt(hex.slice(1), 16);
  return [((n >> 16) & 255) / 255, ((n >> 8) & 255) / 255, (n & 255) / 255, alpha];
}

const GRID_MINOR = rgba('#000000', 0.05);
const GRID_MAJOR = rgba('#000000', 0.11);
const AXIS = rgba('#3d434b', 0.9);
const CIRCLE = rgba('#3d434b', 0.55);
/** A press this close to a point (CSS pixels) picks it up where it is, without a jump. */
const GRAB_RADIUS = 30;
/** A drag this close (CSS pixels) to a half-unit grid line, or a multiple of 15°, lands on it. */
const SNAP_PIXELS = 5;

export interface PlaneHandle {
  /** Names the point in `data-handle` (tests) and in the slide's code: 'z', 'w', 'c'. */
  readonly id: string;
  readonly tone: string;
  /** The accessible name, without the value (added live): "Ponto z". */
  readonly label: Bilingual;
  /**
   * How the point moves (may change as the demo does): 'cartesian' slides along Re and Im (arrow
   * keys; drags snap to the half-unit grid lines), 'polar' turns about 0 (Up/Right counter-clockwise;
   * drags snap to multiples of 15°).
   */
  readonly keys?: 'cartesian' | 'polar';
  get(): Complex;
  /** The reader moved the point to `to` (unrounded); the slide constrains, stores and redraws. */
  move(to: Complex, how: 'drag' | 'key'): void;
}

export interface PlaneLabel {
  readonly text: string;
  /** A superscript after the text (e^{iφ} is text 'e', sup 'iφ'). */
  readonly sup?: string;
  readonly at: Complex;
  readonly tone?: string;
  /** Offset from the point in CSS pixels (x right, y up); default: 14 px away from 0. */
  readonly offset?: readonly [number, number];
  /** Extra classes: 'math' (italic, the default for names), 'small', 'plain'. */
  readonly className?: string;
}

export interface PlaneDrawing {
  readonly painter: PlanePainter;
  readonly view: PlaneView;
}

/** A scene's meshes (e.g. from `withResources`, gl/resources.ts). */
export interface PlaneMeshes {
  setup(gl: WebGL2RenderingContext): void;
  /** Draws meshes with `renderer.drawRotated`, over the grid and under the strokes. */
  draw(gl: WebGL2RenderingContext, renderer: PlaneRenderer, view: PlaneView): void;
  teardown(gl: WebGL2RenderingContext): void;
}

export interface ComplexPlaneOptions {
  /** What the picture shows, for screen readers. */
  readonly label: Bilingual;
  /** Units shown above and below 0; a narrow canvas keeps at least `halfWidth` left and right. */
  readonly halfHeight: number;
  readonly halfWidth?: number;
  /** The unit circle drawn plainly ('faint') or as the figure's subject ('strong'). */
  readonly unitCircle?: 'faint' | 'strong';
  readonly handles: readonly PlaneHandle[];
  /** Strokes, arrows and points of the slide, drawn over the grid (and over the meshes). */
  readonly draw: (drawing: PlaneDrawing) => void;
  /**
   * Points the picture must hold: when one is outside, the view zooms out (by 2, 4, …) until all
   * fit, and back in when they return; never during a drag.
   */
  readonly fit?: () => readonly Complex[];
  /** Labels over the plane, asked for at every frame. */
  readonly labels?: () => readonly PlaneLabel[];
  readonly meshes?: PlaneMeshes;
}

export class ComplexPlane {
  readonly element: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  private readonly frame: HTMLElement;
  private readonly labelLayer: HTMLElement;
  private readonly handleLayer: HTMLElement;
  private readonly buttons = new Map<string, HTMLButtonElement>();
  private readonly hint: HTMLElement;
  private readonly keyHelp: HTMLElement;
  private readonly loop: FrameLoop | null = null;
  private renderer: PlaneRenderer | undefined;
  private readonly painter = new PlanePainter();
  private labelElements: HTMLElement[] = [];
  private tickElements: HTMLElement[] = [];
  private ticksFor = '';
  private zoom = 1;
  private drag: {
    readonly handle: PlaneHandle;
    readonly pointer: number;
    readonly offset: Complex;
  } | null = null;
  private readonly cleanups: (() => void)[] = [];

  constructor(
    host: HTMLElement,
    private readonly options: ComplexPlaneOptions,
  ) {
    this.canvas = h('canvas', { className: 'stage-canvas plane-canvas', role: 'img' });
    this.labelLayer = h('div', { className: 'plane-labels', 'aria-hidden': 'true' });
    this.handleLayer = h('div', { className: 'plane-handles' });
    this.frame = h(
      'div',
      { className: 'stage-frame plane-frame', 'data-keys': 'own' },
      this.canvas,
      this.labelLayer,
      this.handleLayer,
    );
    const helpId = uid('plane-keys');
    this.keyHelp = h('span', { className: 'visually-hidden', id: helpId });
    this.hint = h('p', { className: 'stage-hint' });
    this.element = h('div', { className: 'complex-plane' }, this.frame, this.hint, this.keyHelp);
    host.append(this.element);

    for (const handle of options.handles) {
      const button = h('button', {
        type: 'button',
        className: 'plane-handle',
        'data-handle': handle.id,
        'aria-describedby': helpId,
        'aria-keyshortcuts': 'ArrowUp ArrowDown ArrowLeft ArrowRight',
        style: `--tone: ${handle.tone}`,
      });
      button.addEventListener('keydown', (event) => this.onKey(event, handle));
      this.buttons.set(handle.id, button);
      this.handleLayer.append(button);
    }

    const render = () => {
      this.canvas.setAttribute('aria-label', t(options.label));
      this.hint.textContent = t({
        pt: 'Arraste os pontos (ou toque onde quer levá-los); com o teclado, Tab chega a um ponto e as setas o movem.',
        en: 'Drag the points (or tap where you want one); by keyboard, Tab reaches a point and the arrow keys move it.',
      });
      this.keyHelp.textContent = t({
        pt: 'Setas movem o ponto; com Shift, em passos finos.',
        en: 'Arrow keys move the point; with Shift, in fine steps.',
      });
      this.ticksFor = '';
      this.requestRender();
    };
    render();
    this.cleanups.push(onPreferencesChange(render));

    const gl = createContext(this.canvas);
    if (!gl) {
      this.hint.remove();
      this.handleLayer.remove();
      let box = showNoWebGL(this.canvas, getLanguage());
      this.cleanups.push(onPreferencesChange(() => (box = showNoWebGL(box, getLanguage()))));
      return;
    }
    this.loop = new FrameLoop(this.canvas, gl, {
      setup: (context) => {
        this.renderer = new PlaneRenderer(context);
        options.meshes?.setup(context);
      },
      teardown: (context) => {
        options.meshes?.teardown(context);
        this.renderer?.dispose();
        this.renderer = undefined;
      },
      draw: (context, frame) => this.draw(context, frame.width),
    });

    const down = (event: PointerEvent) => this.onDown(event);
    const move = (event: PointerEvent) => this.onMove(event);
    const up = (event: PointerEvent) => this.onUp(event);
    this.frame.addEventListener('pointerdown', down);
    this.frame.addEventListener('pointermove', move);
    this.frame.addEventListener('pointerup', up);
    this.frame.addEventListener('pointercancel', up);
    this.frame.addEventListener('lostpointercapture', up);
    this.cleanups.push(() => {
      this.frame.removeEventListener('pointerdown', down);
      this.frame.removeEventListener('pointermove', move);
      this.frame.removeEventListener('pointerup', up);
      this.frame.removeEventListener('pointercancel', up);
      this.frame.removeEventListener('lostpointercapture', up);
    });
  }

  /** The mapping between the plane and the canvas, at the canvas's current size. */
  get view(): PlaneView {
    return fitView(
      this.canvas.clientWidth,
      this.canvas.clientHeight,
      this.options.halfHeight * this.zoom,
      (this.options.halfWidth ?? 0) * this.zoom,
    );
  }

  /** Frames drawn so far (idle means none). */
  framesDrawn(): number {
    return this.loop?.framesDrawn ?? 0;
  }

  requestRender(): void {
    this.loop?.requestRender();
  }

  dispose(): void {
    for (const cleanup of this.cleanups) cleanup();
    this.loop?.dispose();
    if (this.loop) releaseContext(this.loop.gl);
    this.element.remove();
  }

  private draw(gl: WebGL2RenderingContext, deviceWidth: number): void {
    const renderer = this.renderer;
    if (!renderer) return;
    if (this.options.fit && !this.drag)
      this.zoom = fitZoom(
        this.canvas.clientWidth,
        this.canvas.clientHeight,
        this.options.halfHeight,
        this.options.halfWidth ?? 0,
        this.options.fit(),
      );
    const view = this.view;
    const ratio = deviceWidth / Math.max(1, view.width);
    renderer.begin(STAGE_PAPER);
    this.painter.begin(view.pixelsPerUnit, ratio);
    this.drawGrid(view);
    renderer.drawPainter(this.painter, view);
    this.options.meshes?.draw(gl, renderer, view);
    this.painter.begin(view.pixelsPerUnit, ratio);
    this.options.draw({ painter: this.painter, view });
    for (const handle of this.options.handles) {
      // The dot under each button: white rim, the point's colour.
      const at = handle.get();
      this.painter.disc(at, 9, [1, 1, 1, 1]);
      this.painter.disc(at, 7, rgba(handle.tone));
    }
    renderer.drawPainter(this.painter, view);
    this.place(view);
  }

  private drawGrid(view: PlaneView): void {
    const p = this.painter;
    const [left, bottom, right, top] = visibleBounds(view);
    const { major, minor } = gridSteps(view.pixelsPerUnit);
    const onMajor = (v: number) => Math.abs(v / major - Math.round(v / major)) < 1e-9;
    for (let i = Math.ceil(left / minor); i * minor <= right; i++) {
      const x = i * minor;
      p.segment([x, bottom], [x, top], 1, onMajor(x) ? GRID_MAJOR : GRID_MINOR);
    }
    for (let i = Math.ceil(bottom / minor); i * minor <= top; i++) {
      const y = i * minor;
      p.segment([left, y], [right, y], 1, onMajor(y) ? GRID_MAJOR : GRID_MINOR);
    }
    const strong = this.options.unitCircle === 'strong';
    p.circle([0, 0], 1, strong ? 2.25 : 1.5, strong ? rgba('#3d434b', 0.75) : CIRCLE);
    const margin = 6 / view.pixelsPerUnit;
    p.arrow([left, 0], [right - margin, 0], 1.5, AXIS, 10);
    p.arrow([0, bottom], [0, top - margin], 1.5, AXIS, 10);
    // Ticks on the axes at the numbered lines.
    const tick = 4 / view.pixelsPerUnit;
    for (const x of numbered(left, right, major)) p.segment([x, -tick], [x, tick], 1.5, AXIS);
    for (const y of numbered(bottom, top, major)) p.segment([-tick, y], [tick, y], 1.5, AXIS);
  }

  /** Moves the buttons and labels to their points, and writes the mapping on the frame. */
  private place(view: PlaneView): void {
    const [ox, oy] = planeToCanvas(view, [0, 0]);
    this.frame.dataset.pixelsPerUnit = view.pixelsPerUnit.toFixed(4);
    this.frame.dataset.originX = ox.toFixed(2);
    this.frame.dataset.originY = oy.toFixed(2);
    for (const handle of this.options.handles) {
      const button = this.buttons.get(handle.id);
      if (!button) continue;
      const [x, y] = planeToCanvas(view, handle.get());
      button.style.transform = `translate(${x.toFixed(1)}px, ${y.toFixed(1)}px)`;
      const value = formatComplex(handle.get(), 2);
      const name = `${t(handle.label)}: ${value}`;
      if (button.getAttribute('aria-label') !== name) button.setAttribute('aria-label', name);
    }
    this.placeTicks(view);
    const labels = this.options.labels?.() ?? [];
    while (this.labelElements.length < labels.length) {
      const element = h('span', { className: 'plane-label' });
      this.labelElements.push(element);
      this.labelLayer.append(element);
    }
    this.labelElements.forEach((element, i) => {
      const label = labels[i];
      element.hidden = !label;
      if (!label) return;
      if (label.sup) element.replaceChildren(label.text, h('sup', {}, label.sup));
      else element.textContent = label.text;
      element.className = `plane-label ${label.className ?? 'math'}`;
      element.style.color = label.tone ?? '';
      const [x, y] = planeToCanvas(view, label.at);
      let dx: number, dy: number;
      if (label.offset) [dx, dy] = label.offset;
      else {
        const length = Math.hypot(label.at[0], label.at[1]);
        [dx, dy] =
          length > 1e-9 ? [(14 * label.at[0]) / length, (14 * label.at[1]) / length] : [12, 12];
      }
      const inside = (u: number, v: number, margin = 10) =>
        u >= margin && u <= view.width - margin && v >= margin && v <= view.height - margin;
      const shown = inside(x, y, 0);
      // A point in the picture whose name would leave it (a tip near the edge): the name goes
      // beside the point instead, on whichever side has room, not squeezed against the edge.
      if (shown && !inside(x + dx, y - dy))
        [dx, dy] = inside(x + dy, y + dx) ? [dy, -dx] : [-dy, dx];
      // Kept inside the picture, so a point off the edge still shows its name at the edge, with an
      // arrow that says which way the point is.
      const px = Math.min(view.width - 10, Math.max(10, x + dx));
      const py = Math.min(view.height - 10, Math.max(10, y - dy));
      if (!shown) element.prepend(towards(x - view.width / 2, view.height / 2 - y));
      element.style.transform = `translate(${px.toFixed(1)}px, ${py.toFixed(1)}px) translate(-50%, -50%)`;
    });
  }

  /** The numbers along the axes, and Re / Im at their ends (rebuilt when the size changes). */
  private placeTicks(view: PlaneView): void {
    const key = `${view.width}x${view.height}x${view.pixelsPerUnit}:${getLanguage()}`;
    if (key === this.ticksFor) return;
    this.ticksFor = key;
    for (const element of this.tickElements) element.remove();
    this.tickElements = [];
    const [left, bottom, right, top] = visibleBounds(view);
    const put = (text: string, at: Complex, dx: number, dy: number, className: string) => {
      const [x, y] = planeToCanvas(view, at);
      const element = h('span', { className: `plane-label ${className}` }, text);
      element.style.transform = `translate(${(x + dx).toFixed(1)}px, ${(y - dy).toFixed(1)}px) translate(-50%, -50%)`;
      this.tickElements.push(element);
      this.labelLayer.prepend(element);
    };
    const number = (n: number) => formatNumber(n, 0);
    const { major } = gridSteps(view.pixelsPerUnit);
    for (const x of numbered(left, right, major)) put(number(x), [x, 0], 0, -13, 'tick');
    for (const y of numbered(bottom, top, major)) {
      const text = y === 1 ? 'i' : y === -1 ? '−i' : `${number(y)}i`;
      put(text, [0, y], -14, 0, 'tick tick-im');
    }
    put('0', [0, 0], -9, -11, 'tick');
    put('Re', [right, 0], -16, 13, 'axis-name');
    put('Im', [0, top], 18, -10, 'axis-name');
  }

  private onKey(event: KeyboardEvent, handle: PlaneHandle): void {
    const arrows: Record<string, Complex> = {
      ArrowRight: [1, 0],
      ArrowLeft: [-1, 0],
      ArrowUp: [0, 1],
      ArrowDown: [0, -1],
    };
    const direction = arrows[event.key];
    if (!direction || event.altKey || event.ctrlKey || event.metaKey) return;
    event.preventDefault();
    const z = handle.get();
    if (handle.keys === 'polar') {
      // Up and right turn counter-clockwise (the positive angle), down and left clockwise.
      const sign = direction[0] + direction[1];
      const step = ((event.shiftKey ? 1 : 5) * Math.PI) / 180;
      const r = Math.hypot(z[0], z[1]) || 1;
      const angle = Math.atan2(z[1], z[0]) + sign * step;
      handle.move([r * Math.cos(angle), r * Math.sin(angle)], 'key');
    } else {
      const step = event.shiftKey ? 0.01 : 0.1;
      handle.move([z[0] + direction[0] * step, z[1] + direction[1] * step], 'key');
    }
  }

  private pointAt(event: PointerEvent): [number, number] {
    const rect = this.canvas.getBoundingClientRect();
    return canvasToPlane(this.view, event.clientX - rect.left, event.clientY - rect.top);
  }

  private onDown(event: PointerEvent): void {
    if (event.button !== 0 || this.options.handles.length === 0) return;
    const view = this.view;
    const at = this.pointAt(event);
    const target = (event.target as Element | null)?.closest<HTMLElement>('.plane-handle');
    let handle = this.options.handles.find((h) => h.id === target?.dataset.handle);
    let distance = 0;
    if (!handle) {
      // The nearest point takes the press.
      let best = Infinity;
      for (const candidate of this.options.handles) {
        const z = candidate.get();
        const d = Math.hypot(z[0] - at[0], z[1] - at[1]) * view.pixelsPerUnit;
        if (d < best) [best, handle] = [d, candidate];
      }
      distance = best;
    }
    if (!handle) return;
    event.preventDefault();
    const z = handle.get();
    // Near the point: hold it where it was grabbed. Farther: the point jumps to the press.
    const offset: Complex = distance <= GRAB_RADIUS ? [z[0] - at[0], z[1] - at[1]] : [0, 0];
    this.drag = { handle, pointer: event.pointerId, offset };
    this.buttons.get(handle.id)?.focus({ preventScroll: true });
    try {
      this.frame.setPointerCapture(event.pointerId);
    } catch {
      // A synthetic pointer (tests) cannot be captured; moves over the frame still arrive.
    }
    this.frame.classList.add('dragging');
    if (distance > GRAB_RADIUS)
      handle.move(
        snapDrag(
          at,
          handle.keys ?? 'cartesian',
          SNAP_PIXELS / view.pixelsPerUnit,
          gridSteps(view.pixelsPerUnit).minor,
        ),
        'drag',
      );
  }

  private onMove(event: PointerEvent): void {
    const drag = this.drag;
    if (!drag || event.pointerId !== drag.pointer) return;
    const at = this.pointAt(event);
    const to: Complex = [at[0] + drag.offset[0], at[1] + drag.offset[1]];
    const { pixelsPerUnit } = this.view;
    drag.handle.move(
      snapDrag(
        to,
        drag.handle.keys ?? 'cartesian',
        SNAP_PIXELS / pixelsPerUnit,
        gridSteps(pixelsPerUnit).minor,
      ),
      'drag',
    );
  }

  private onUp(event: PointerEvent): void {
    if (!this.drag || event.pointerId !== this.drag.pointer) return;
    this.drag = null;
    this.frame.classList.remove('dragging');
    // The view may zoom again now (to hold a point dragged past the edge).
    this.requestRender();
  }
}

/** The multiples of `step` from `from` to `to`, leaving out 0 and those too near the ends. */
function numbered(from: number, to: number, step: number): number[] {
  const out: number[] = [];
  const margin = 0.25 * step;
  for (let i = Math.ceil((from + margin) / step); i * step <= to - margin; i++)
    if (i !== 0) out.push(i * step);
  return out;
}

/** The arrow among ← ↙ ↓ ↘ → ↗ ↑ ↖ nearest the direction (dx, dy), y up. */
function towards(dx: number, dy: number): string {
  const arrows = ['→', '↗', '↑', '↖', '←', '↙', '↓', '↘'];
  const octant = Math.round(Math.atan2(dy, dx) / (Math.PI / 4));
  return `${arrows[(octant + 8) % 8] ?? ''} `;
}
