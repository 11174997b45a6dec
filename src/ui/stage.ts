/**
 * A demo's 3D stage: the canvas with its WebGL2 context and frame loop, an orbiting camera the
 * reader drags (with sliders as the keyboard alternative), and clean-up when the page is left.
 */
import { mat4, type ReadonlyVec3 } from 'gl-matrix';
import { createContext, showNoWebGL } from '../gl/context';
import { FrameLoop, type FrameInfo } from '../gl/frame';
import { lookAtPerspective } from '../gl/renderer';
import { h } from './dom';
import { getLanguage, onPreferencesChange } from './preferences';
import { t, type Bilingual } from './strings';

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

export interface Stage {
  readonly canvas: HTMLCanvasElement;
  readonly camera: OrbitCamera;
  requestRender(): void;
  /** Frames drawn so far (tests check that idle means none). */
  framesDrawn(): number;
  /** Called after the reader drags the camera. */
  onCameraChange: (() => void) | null;
  dispose(): void;
}

const MAX_ELEVATION = (85 * Math.PI) / 180;

/**
 * Puts a canvas in `host` and runs `scene` in it. Without WebGL2 the canvas is replaced by a clear
 * message and null is returned.
 */
export function createStage(
  host: HTMLElement,
  label: Bilingual,
  scene: StageScene,
  camera: OrbitCamera,
): Stage | null {
  const canvas = h('canvas', { className: 'stage-canvas', role: 'img' });
  const hint = h('p', { className: 'stage-hint' });
  host.append(canvas, hint);
  const renderLabels = () => {
    canvas.setAttribute('aria-label', t(label));
    hint.textContent = t('dragHint');
  };
  renderLabels();
  const unsubscribe = onPreferencesChange(renderLabels);
  const gl = createContext(canvas);
  if (!gl) {
    hint.remove();
    showNoWebGL(canvas, getLanguage());
    unsubscribe();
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
    },
  });

  // Dragging orbits the camera: horizontal motion turns about Z, vertical tilts.
  let drag: { x: number; y: number; azimuth: number; elevation: number; id: number } | null = null;
  const onDown = (event: PointerEvent) => {
    if (event.button !== 0) return;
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
  canvas.addEventListener('pointerdown', onDown);
  canvas.addEventListener('pointermove', onMove);
  canvas.addEventListener('pointerup', onUp);
  canvas.addEventListener('pointercancel', onUp);

  const stage: Stage = {
    canvas,
    camera,
    requestRender: () => loop.requestRender(),
    framesDrawn: () => loop.framesDrawn,
    onCameraChange: null,
    dispose() {
      canvas.removeEventListener('pointerdown', onDown);
      canvas.removeEventListener('pointermove', onMove);
      canvas.removeEventListener('pointerup', onUp);
      canvas.removeEventListener('pointercancel', onUp);
      unsubscribe();
      loop.dispose();
      // Give the context back at once (browsers keep only about 16 alive).
      gl.getExtension('WEBGL_lose_context')?.loseContext();
    },
  };
  return stage;
}

function wrap(angle: number): number {
  return Math.atan2(Math.sin(angle), Math.cos(angle));
}
