/**
 * A demo's 3D stage: the canvas with its WebGL2 context and frame loop, an orbiting camera the
 * reader drags (with sliders as the keyboard alternative), and clean-up when the page is left.
 */
import { mat4, type ReadonlyMat4, type ReadonlyVec3 } from 'gl-matrix';
import { createContext, releaseContext, showNoWebGL } from '../../gl/context';
import { FrameLoop, type FrameInfo } from '../../gl/frame';
import { lookAtPerspective } from '../../gl/renderer';
import { h } from '../shell/dom';
import { getLanguage, onPreferencesChange } from '../shell/preferences';
import { t, type Bilingual } from '../shell/strings';

/** The stage's background, the warm paper of the page (RGB, 0–1). */
export const STAGE_PAPER: readonly [number, number, number] = [0.97, 0.965, 0.95];

/** Starts a frame: the stage's background, and an empty depth buffer. */
export function clearStage(gl: WebGL2RenderingContext): void {
  gl.clearColor(STAGE_PAPER[0], STAGE_PAPER[1], STAGE_PAPER[2], 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
}

export interface StageScene {
  setup(gl: WebGL2RenderingContext): void;
  draw(gl: WebGL2RenderingContext, frame: FrameInfo, viewProjection: mat4): void;
  teardown(gl: WebGL2RenderingContext): void;
}

export interface OrbitCamera {
  /** Angle around the vertical axis (Z), radians. */
  azimuth: number;
  /** Angle above the horizontal plane, radians, within ±85°. */
  elevation: number;
  distance: number;
  target: ReadonlyVec3;
}

/** A text label pinned to a point of the scene (the letters of the axes: colour is not enough). */
export interface StageLabel {
  readonly text: string;
  /** CSS class, e.g. 'axis-x'. */
  readonly className: string;
  /** World position, read at every frame. */
  readonly at: () => ReadonlyVec3;
  /** A CSS colour for the text, when a class per label would be too many (paths of a plot). */
  readonly color?: string;
}

/**
 * A label as the frame places it: at (x, y), CSS pixels over the canvas, where its point projects
 * unless `onLabelsPlaced` moves it.
 */
export interface PlacedLabel {
  readonly label: StageLabel;
  /** Hidden when its point is behind the camera. */
  readonly element: HTMLElement;
  x: number;
  y: number;
}

export interface Stage {
  readonly canvas: HTMLCanvasElement;
  /** Replaces the labels drawn over the scene. */
  setLabels(labels: readonly StageLabel[]): void;
  readonly camera: OrbitCamera;
  /** The view-projection of the last frame drawn (to pick points under the pointer). */
  readonly viewProjection: ReadonlyMat4;
  requestRender(): void;
  /** Frames drawn so far (tests check that idle means none). */
  framesDrawn(): number;
  /** Called after the reader drags the camera. */
  onCameraChange: (() => void) | null;
  /** Called in each frame once the labels' points are projected, to move some (label-sides.ts). */
  onLabelsPlaced: ((labels: readonly PlacedLabel[]) => void) | null;
  /**
   * Asked first on each primary pointer press on the canvas: returning true keeps the press for the
   * scene (to drag something of its own), and the camera does not orbit. Null: always orbit.
   */
  claimPointer: ((event: PointerEvent) => boolean) | null;
  dispose(): void;
}

const MAX_ELEVATION = (85 * Math.PI) / 180;

export interface StageOptions {
  /** Whether dragging the canvas orbits the camera (default true); off when the drag does something else. */
  readonly orbit?: boolean;
  /** The hint under the canvas (default: the orbit hint, `dragHint`). */
  readonly hint?: Bilingual;
}

/**
 * Labels x, y, z at the tips of the world's axis arrows of the given length, placed at `origin`:
 * lower case, as the site writes the world's fixed axes (upper case is a body's, in the Euler
 * sequences' convention).
 */
export function axisLabels(length: number, origin: ReadonlyVec3 = [0, 0, 0]): StageLabel[] {
  const reach = length * 1.12;
  return (['x', 'y', 'z'] as const).map((axis, i) => ({
    text: axis,
    className: `axis-${axis}`,
    at: () => [
      origin[0] + (i === 0 ? reach : 0),
      origin[1] + (i === 1 ? reach : 0),
      origin[2] + (i === 2 ? reach : 0),
    ],
  }));
}

/**
 * Puts a canvas in `host` and runs `scene` in it. Without WebGL2 the canvas is replaced by a clear
 * message and null is returned.
 */
export function createStage(
  host: HTMLElement,
  label: Bilingual,
  scene: StageScene,
  camera: OrbitCamera,
  options: StageOptions = {},
): Stage | null {
  const orbit = options.orbit ?? true;
  const canvas = h('canvas', { className: 'stage-canvas', role: 'img' });
  const overlay = h('div', { className: 'stage-labels', 'aria-hidden': 'true' });
  const frame = h('div', { className: 'stage-frame' }, canvas, overlay);
  const hint = h('p', { className: 'stage-hint' });
  host.append(frame, hint);
  let labels: PlacedLabel[] = [];
  const renderLabels = () => {
    canvas.setAttribute('aria-label', t(label));
    hint.textContent = t(options.hint ?? 'dragHint');
  };
  renderLabels();
  const unsubscribe = onPreferencesChange(renderLabels);
  const gl = createContext(canvas);
  if (!gl) {
    hint.remove();
    unsubscribe();
    let box = showNoWebGL(canvas, getLanguage());
    // The message follows the language like the rest of the page (for the page's lifetime).
    onPreferencesChange(() => {
      box = showNoWebGL(box, getLanguage());
    });
    return null;
  }
  const viewProjection = mat4.create();
  const eye = new Float32Array(3);
  const loop = new FrameLoop(canvas, gl, {
    setup: (context) => scene.setup(context),
    teardown: (context) => scene.teardown(context),
    draw: (context, frame) => {
      const { azimuth, elevation, distance, target } = camera;
      eye[0] = target[0] + distance * Math.cos(elevation) * Math.cos(azimuth);
      eye[1] = target[1] + distance * Math.cos(elevation) * Math.sin(azimuth);
      eye[2] = target[2] + distance * Math.sin(elevation);
      lookAtPerspective(viewProjection, eye, target, frame.width / frame.height);
      scene.draw(context, frame, viewProjection);
      placeLabels();
    },
  });

  // Dragging orbits the camera: horizontal motion turns about Z, vertical tilts.
  let drag: { x: number; y: number; azimuth: number; elevation: number; id: number } | null = null;
  const onDown = (event: PointerEvent) => {
    if (event.button !== 0) return;
    if (stage.claimPointer?.(event)) return;
    canvas.setPointerCapture(event.pointerId);
    drag = {
      x: event.clientX,
      y: event.clientY,
      azimuth: camera.azimuth,
      elevation: camera.elevation,
      id: event.pointerId,
    };
  };
  const onMove = (event: PointerEvent) => {
    if (!drag || event.pointerId !== drag.id) return;
    const scale = Math.PI / Math.max(200, canvas.clientWidth);
    camera.azimuth = wrap(drag.azimuth - (event.clientX - drag.x) * scale);
    camera.elevation = Math.max(
      -MAX_ELEVATION,
      Math.min(MAX_ELEVATION, drag.elevation + (event.clientY - drag.y) * scale),
    );
    loop.requestRender();
    stage.onCameraChange?.();
  };
  const onUp = (event: PointerEvent) => {
    if (drag && event.pointerId === drag.id) drag = null;
  };
  if (orbit) {
    canvas.addEventListener('pointerdown', onDown);
    canvas.addEventListener('pointermove', onMove);
    canvas.addEventListener('pointerup', onUp);
    canvas.addEventListener('pointercancel', onUp);
  }

  // Each label goes where its point projects, in CSS pixels over the canvas.
  const clip = new Float32Array(4);
  const placeLabels = () => {
    for (const entry of labels) {
      const { label, element } = entry;
      const p = label.at();
      for (let r = 0; r < 4; r++) {
        clip[r] =
          (viewProjection[r] as number) * p[0] +
          (viewProjection[4 + r] as number) * p[1] +
          (viewProjection[8 + r] as number) * p[2] +
          (viewProjection[12 + r] as number);
      }
      const w = clip[3] as number;
      const visible = w > 0;
      element.hidden = !visible;
      if (!visible) continue;
      entry.x = (((clip[0] as number) / w + 1) / 2) * canvas.clientWidth;
      entry.y = ((1 - (clip[1] as number) / w) / 2) * canvas.clientHeight;
    }
    stage.onLabelsPlaced?.(labels);
    // One write per label and frame (a second, moving it back, would restyle them every frame).
    for (const { element, x, y } of labels)
      if (!element.hidden)
        element.style.transform = `translate(${x.toFixed(1)}px, ${y.toFixed(1)}px)`;
  };

  const stage: Stage = {
    canvas,
    setLabels(next) {
      labels = next.map((label) => {
        const element = h('span', { className: `stage-label ${label.className}` }, label.text);
        if (label.color) element.style.color = label.color;
        return { label, element, x: 0, y: 0 };
      });
      overlay.replaceChildren(...labels.map((l) => l.element));
      loop.requestRender();
    },
    camera,
    viewProjection,
    requestRender: () => loop.requestRender(),
    framesDrawn: () => loop.framesDrawn,
    onCameraChange: null,
    onLabelsPlaced: null,
    claimPointer: null,
    dispose() {
      canvas.removeEventListener('pointerdown', onDown);
      canvas.removeEventListener('pointermove', onMove);
      canvas.removeEventListener('pointerup', onUp);
      canvas.removeEventListener('pointercancel', onUp);
      unsubscribe();
      loop.dispose();
      releaseContext(gl);
    },
  };
  return stage;
}

function wrap(angle: number): number {
  return Math.atan2(Math.sin(angle), Math.cos(angle));
}
