/**
 * The gimbal rig of the slides on Euler angles and gimbal lock: three nested rings carrying the
 * airplane, each coloured by the axis it turns about, as every axis on the site: X red, Y green,
 * Z blue (the lecture's figure colours them by place instead, RGB = yaw, pitch, roll, so its red
 * ring turns about z; the slide's text says so). The outer ring turns about the world's first axis
 * of the sequence, the middle ring about the outer ring's second axis, the inner ring about the
 * middle ring's third (src/math/gimbal.ts).
 *
 * Each ring can be dragged with the pointer (mouse, pen or finger): the ring under the pointer, or
 * within a band of screen pixels beside it, is picked by a ray against the rings (ring-drag.ts) and
 * turned by the angle swept about its axis; anywhere else the drag orbits the camera. The ring a
 * press would take is outlined while the mouse hovers it. A press anywhere on the canvas gives it
 * the keyboard: ← and → then turn the last ring taken (outlined too), ↑ and ↓ pick another, and
 * the page does not change slide. At the lock, the two rings whose axes line up are drawn
 * with an amber outline, and the paths the model's tip would trace as α alone or γ alone changed
 * (dark solid, magenta dashed: colours no axis uses) fall on the same circle.
 *
 * The rig draws and reports; the slide owns the angles' controls and the URL.
 */
import type { mat4, quat, vec3 } from 'gl-matrix';
import { createGpuMesh, type GpuMesh } from '../../gl/buffers';
import {
  AXIS_COLORS,
  createAirplane,
  createGimbalRing,
  createGimbalStand,
  createSphere,
  createTraceCircle,
  createTorus,
  MeshBuilder,
  type Color,
  type Vec3,
} from '../../gl/geometry';
import { FIELD_OF_VIEW, MeshRenderer } from '../../gl/renderer';
import {
  circleAbout,
  gimbalFrames,
  lockAngle,
  nearestLockBeta,
  ringAxis,
  ringHeldAxis,
  type AxisOrder,
  type RingIndex,
} from '../../math/gimbal';
import { greatCircleRotation } from '../../math/sphere';
import { hamilton, quatFromMat3, rotateVec3 } from '../../math/quat';
import { sequenceAxes, wrapAngle } from '../../math/euler';
import { onPreferencesChange } from '../shell/preferences';
import {
  createRay,
  pickRing,
  pointerRay,
  projectPoint,
  RingDrag,
  type View,
} from '../pointer/ring-drag';
import { clearStage, createStage, type Stage, type StageLabel } from './stage';
import { t, type Bilingual } from '../shell/strings';

export type Angles = readonly [number, number, number];

/** Ring radii, outer to inner (the airplane reaches about 1.25 from its centre). */
export const RING_RADII = [2.05, 1.75, 1.45] as const;
const TUBE = 0.055;
const STAND_REACH = 2.32;
/** The paths of the traced point, α alone and γ alone: colours no axis uses. */
export const PATH_COLORS: { readonly alpha: Color; readonly gamma: Color } = {
  alpha: [0.2, 0.22, 0.28],
  gamma: [0.8, 0.2, 0.62],
};
const HALO: Color = [1, 0.74, 0.1];
const STAND: Color = [0.48, 0.5, 0.54];
const WORLD_AXIS_LENGTH = 2.2;
/** The greek letter of each ring's angle. */
export const RING_ANGLES = ['α', 'β', 'γ'] as const;
/** Below this angle between the outer and inner axes the rig counts as locked (half a step). */
export const LOCK_THRESHOLD = (0.25 * Math.PI) / 180;
/** A drag of the middle ring this close to a lock snaps onto it, so the lock can be reached. */
const SNAP = (1.5 * Math.PI) / 180;
/** Where each ring's label sits, as an angle around the ring from its pin. */
const LABEL_AT = [(50 * Math.PI) / 180, (130 * Math.PI) / 180, (230 * Math.PI) / 180] as const;
/**
 * How far beside a ring's drawn tube a press still takes it, CSS pixels: a finger (or a pen) is
 * less precise than a mouse pointer.
 */
const SLACK = { mouse: 12, touch: 22 };
/** The outline of the ring under the pointer: dark, so it shows on the light background. */
const OUTLINE: Color = [0.12, 0.13, 0.16];
/** A turn by the keyboard (with Shift, ten times as much). */
const KEY_STEP = Math.PI / 180;

/** How an axis letter turns the airplane (nose +X, left wing +Y, fin +Z). */
export const MOTION_NAMES: Readonly<Record<'X' | 'Y' | 'Z', Bilingual>> = {
  X: { pt: 'rolagem', en: 'roll' },
  Y: { pt: 'arfagem', en: 'pitch' },
  Z: { pt: 'guinada', en: 'yaw' },
};

/** Ring `ring`'s colour: that of the axis it turns about (X red, Y green, Z blue). */
export function ringColor(order: AxisOrder, ring: RingIndex): Color {
  return AXIS_COLORS[sequenceAxes(order)[ring]];
}

/** A world axis's line: its colour, faded toward white so the rings stand out in front of it. */
function worldAxisColor(axis: 0 | 1 | 2): Color {
  const [r, g, b] = AXIS_COLORS[axis];
  return [0.5 + 0.5 * r, 0.5 + 0.5 * g, 0.5 + 0.5 * b];
}

/** The point of the airplane whose path is traced (its nose, or its left wing tip), named. */
export function tracedPoint(order: AxisOrder): { point: Vec3; name: Bilingual } {
  // The inner ring turning about the nose's own axis (X) would leave the nose in place.
  return order[2] === 'X'
    ? {
        point: [0, 1.01, 0],
        name: { pt: 'da ponta da asa esquerda', en: 'of the left wing tip' },
      }
    : { point: [1.2, 0, 0], name: { pt: 'do nariz', en: 'of the nose' } };
}

export interface GimbalRigOptions {
  readonly label: Bilingual;
  readonly order: AxisOrder;
  readonly angles: Angles;
  readonly traces: boolean;
  /** Where the camera starts: angles about Z and above the ground, radians. */
  readonly view?: { readonly azimuth: number; readonly elevation: number };
  /** Add the airplane's motion names (guinada, arfagem, rolagem) to the rings' labels. */
  readonly motionNames?: boolean;
  /** A ring was dragged (or turned by a key): the new angles (the middle one may have snapped). */
  readonly onDrag: (angles: Angles) => void;
}

/** What the end-to-end tests use to drive the rig (documented test hook; see tests/e2e). */
export interface GimbalRigTestHook {
  /**
   * Where, in CSS pixels from the canvas's top left, the point of ring `ring`'s centre circle
   * `phiRadians` around from its pin (65° unless given) appears after the ring has turned
   * `turnRadians` further about its axis; null if behind the camera.
   */
  ringHandle(
    ring: RingIndex,
    turnRadians: number,
    phiRadians?: number,
  ): { x: number; y: number } | null;
  /**
   * The ring a press at (x, y) (CSS pixels in the canvas) would take, or null; by a mouse unless
   * `pointerType` says otherwise.
   */
  pickAt(x: number, y: number, pointerType?: string): RingIndex | null;
  /** The ring drawn outlined (under the pointer, dragged, or the keys' when focused), or null. */
  highlighted(): RingIndex | null;
  /**
   * Draws `frames` frames at once, each waited for, and returns their mean time in ms; with
   * `rebuildTraces` each frame also rebuilds the two paths, as a frame of a drag does.
   */
  timeFrames(frames: number, rebuildTraces?: boolean): number;
}

declare global {
  interface Window {
    /** Set by the gimbal rig in test builds (`--mode test`) only. */
    gimbalRigTest?: GimbalRigTestHook;
  }
}

export class GimbalRig {
  readonly stage: Stage | null;
  private order: AxisOrder;
  private readonly angles = new Float64Array(3);
  private traces: boolean;
  private readonly frames: readonly [quat, quat, quat] = [
    new Float64Array(4),
    new Float64Array(4),
    new Float64Array(4),
  ];
  /** Each ring's mesh orientation: its frame times its mount (local X to its axis). */
  private readonly placed: readonly [quat, quat, quat] = [
    new Float64Array(4),
    new Float64Array(4),
    new Float64Array(4),
  ];
  private readonly mounts: [quat, quat, quat] = [
    new Float64Array(4),
    new Float64Array(4),
    new Float64Array(4),
  ];
  private locked = false;
  private hovered: RingIndex | null = null;
  /** The ring the arrow keys turn: the last one taken by the pointer (or by ↑/↓). */
  private selected: RingIndex = 0;
  private focused = false;
  private drag: {
    ring: RingIndex;
    id: number;
    motion: RingDrag;
    start: number;
  } | null = null;
  private readonly viewProjection = new Float32Array(16);
  private readonly unsubscribe: () => void;
  private readonly listeners: [keyof HTMLElementEventMap, EventListener][] = [];

  // GL resources (made in setup, again after a lost context).
  private renderer: MeshRenderer | undefined;
  private gpu:
    | {
        rings: GpuMesh[];
        halos: GpuMesh[];
        outlines: GpuMesh[];
        stand: GpuMesh;
        axes: GpuMesh;
        worldAxes: GpuMesh;
        airplane: GpuMesh;
        marker: GpuMesh;
      }
    | undefined;
  /** The sequence the ring meshes were coloured for (a new sequence may recolour them). */
  private builtRingsFor: AxisOrder | null = null;
  private traceMeshes: { alpha: GpuMesh | null; gamma: GpuMesh | null } = {
    alpha: null,
    gamma: null,
  };
  /** The radii the path meshes were built for (only the radius needs new geometry). */
  private builtRadii = { alpha: -1, gamma: -1 };
  private readonly traceCircles = {
    alpha: { centre: new Float64Array(3), radius: 0, rotation: new Float64Array(4) },
    gamma: { centre: new Float64Array(3), radius: 0, rotation: new Float64Array(4) },
  };
  private readonly tip: vec3 = new Float64Array(3);
  private readonly axis: vec3 = new Float64Array(3);

  constructor(
    host: HTMLElement,
    private readonly options: GimbalRigOptions,
  ) {
    this.order = options.order;
    this.angles.set(options.angles);
    this.traces = options.traces;
    this.computeMounts();
    this.update();
    this.stage = createStage(
      host,
      options.label,
      {
        setup: (gl) => this.setup(gl),
        draw: (gl, _frame, viewProjection) => this.draw(gl, viewProjection),
        teardown: () => this.teardown(),
      },
      {
        azimuth: options.view?.azimuth ?? (-38 * Math.PI) / 180,
        elevation: options.view?.elevation ?? (20 * Math.PI) / 180,
        distance: 7.9,
        target: [0, 0, 0],
      },
      {
        hint: {
          pt: 'Arraste um anel para girá-lo; arraste fora dos anéis para girar a câmera. Depois de um clique na figura, ← e → giram o anel contornado, ↑ e ↓ escolhem outro.',
          en: 'Drag a ring to turn it; drag anywhere else to orbit the camera. After a click on the picture, ← and → turn the outlined ring, ↑ and ↓ pick another.',
        },
      },
    );
    this.unsubscribe = onPreferencesChange(() => this.renderLabels());
    if (this.stage) {
      const canvas = this.stage.canvas;
      // Keys over the stage belong to the stage: a press anywhere on it gives it the keyboard.
      canvas.tabIndex = 0;
      this.stage.claimPointer = (event) => this.onDown(event);
      this.listen('pointerdown', () => canvas.focus({ preventScroll: true }));
      this.listen('pointermove', (event) => this.onMove(event as PointerEvent));
      this.listen('pointerup', (event) => this.onUp(event as PointerEvent));
      this.listen('pointercancel', (event) => this.onUp(event as PointerEvent));
      this.listen('pointerleave', () => this.setHovered(null));
      this.listen('keydown', (event) => this.onKey(event as KeyboardEvent));
      this.listen('focus', () => this.setFocused(true));
      this.listen('blur', () => this.setFocused(false));
      this.renderLabels();
      if (import.meta.env.MODE === 'test') window.gimbalRigTest = this.testHook();
    }
  }

  get sequence(): AxisOrder {
    return this.order;
  }

  /** Whether the outer and inner rings turn about the same line (within LOCK_THRESHOLD). */
  get isLocked(): boolean {
    return this.locked;
  }

  setOrder(order: AxisOrder): void {
    this.order = order;
    this.computeMounts();
    this.changed();
    this.renderLabels();
  }

  setAngles(angles: Angles): void {
    this.angles.set(angles);
    this.changed();
  }

  setTraces(on: boolean): void {
    this.traces = on;
    this.stage?.requestRender();
  }

  dispose(): void {
    const canvas = this.stage?.canvas;
    for (const [type, listener] of this.listeners) canvas?.removeEventListener(type, listener);
    this.unsubscribe();
    this.stage?.dispose();
    if (window.gimbalRigTest) delete window.gimbalRigTest;
  }

  private listen(type: keyof HTMLElementEventMap, listener: EventListener): void {
    this.stage?.canvas.addEventListener(type, listener);
    this.listeners.push([type, listener]);
  }

  private changed(): void {
    const wasLocked = this.locked;
    this.update();
    if (wasLocked !== this.locked) this.renderLabels();
    this.stage?.requestRender();
  }

  /** Ring frames and orientations, the lock, the traced circles: everything the angles decide. */
  private update(): void {
    gimbalFrames(this.frames, this.angles, this.order);
    for (let k = 0; k < 3; k++) {
      hamilton(this.placed[k] as quat, this.frames[k] as quat, this.mounts[k] as quat);
    }
    this.locked = lockAngle(this.angles, this.order) < LOCK_THRESHOLD;
    // The traced point now, and the circles it would run along as α alone, or γ alone, changed.
    rotateVec3(this.tip, this.frames[2], tracedPoint(this.order).point);
    for (const [name, ring] of [
      ['alpha', 0],
      ['gamma', 2],
    ] as const) {
      ringAxis(this.axis, this.frames, this.order, ring);
      const circle = this.traceCircles[name];
      circle.radius = circleAbout(circle.centre, this.tip, this.axis);
      greatCircleRotation(circle.rotation, [0, 0, 1], this.axis);
    }
  }

  /** For each ring, the turn taking the torus's plane (local X, Y) to (its axis, the held axis). */
  private computeMounts(): void {
    const axes = sequenceAxes(this.order);
    const basis = (out: quat, along: number, held: number) => {
      const m = new Float64Array(9);
      m[along] = 1; // column 0: local X goes to the ring's axis
      m[3 + held] = 1; // column 1: local Y goes to the held axis
      // column 2: X × Y, so the basis stays right-handed
      const third = 3 - along - held;
      const even = (held - along + 3) % 3 === 1;
      m[6 + third] = even ? 1 : -1;
      quatFromMat3(out, m);
    };
    for (const k of [0, 1, 2] as const) {
      basis(this.mounts[k], axes[k], ringHeldAxis(this.order, k));
    }
  }

  private setup(gl: WebGL2RenderingContext): void {
    this.renderer = new MeshRenderer(gl);
    // After a lost context the old paths died with it: build them anew.
    this.traceMeshes = { alpha: null, gamma: null };
    this.builtRadii = { alpha: -1, gamma: -1 };
    const worldAxes = new MeshBuilder('lines');
    for (const i of [0, 1, 2] as const) {
      const end = [0, 0, 0].map((_, k) => (k === i ? WORLD_AXIS_LENGTH : 0)) as unknown as Vec3;
      worldAxes.segment([-end[0], -end[1], -end[2]], end, worldAxisColor(i));
    }
    // Each ring's axis as a thin line in its colour, past the ring on both sides.
    const axisLines = new MeshBuilder('lines');
    this.builtRingsFor = null;
    this.gpu = {
      rings: [],
      halos: [0, 1, 2].map((k) =>
        createGpuMesh(gl, createTorus(RING_RADII[k as RingIndex], TUBE * 2.1, HALO, 32, 6)),
      ),
      // Thinner than the amber halo, which it does not hide at the lock.
      outlines: [0, 1, 2].map((k) =>
        createGpuMesh(gl, createTorus(RING_RADII[k as RingIndex], TUBE * 1.7, OUTLINE, 32, 6)),
      ),
      stand: createGpuMesh(gl, createGimbalStand(RING_RADII[0] + TUBE, STAND_REACH, STAND)),
      axes: createGpuMesh(gl, axisLines.segment([-1, 0, 0], [1, 0, 0], [1, 1, 1]).build()),
      worldAxes: createGpuMesh(gl, worldAxes.build()),
      airplane: createGpuMesh(gl, createAirplane()),
      marker: createGpuMesh(gl, createSphere(0.1, [1, 0.74, 0.1], 10, 5)),
    };
  }

  private teardown(): void {
    this.renderer?.dispose();
    if (this.gpu) {
      const { rings, halos, outlines, ...rest } = this.gpu;
      for (const mesh of [...rings, ...halos, ...outlines, ...Object.values(rest)]) mesh.dispose();
    }
    this.traceMeshes.alpha?.dispose();
    this.traceMeshes.gamma?.dispose();
    this.traceMeshes = { alpha: null, gamma: null };
    this.builtRadii = { alpha: -1, gamma: -1 };
    this.renderer = undefined;
    this.gpu = undefined;
  }

  /** Builds the rings again in their axes' colours when the sequence has changed. */
  private rebuildRings(gl: WebGL2RenderingContext, gpu: { rings: GpuMesh[] }): void {
    if (this.builtRingsFor === this.order) return;
    for (const mesh of gpu.rings) mesh.dispose();
    gpu.rings = ([0, 1, 2] as const).map((k) =>
      createGpuMesh(
        gl,
        createGimbalRing(
          RING_RADII[k],
          TUBE,
          ringColor(this.order, k),
          k === 0 ? RING_RADII[0] + TUBE : RING_RADII[(k - 1) as RingIndex],
        ),
      ),
    );
    this.builtRingsFor = this.order;
  }

  /** Builds the two paths' meshes again where their radius changed (the rest is a transform). */
  private rebuildTraces(gl: WebGL2RenderingContext): void {
    const style = {
      alpha: { width: 0.022, color: PATH_COLORS.alpha, dashed: false },
      // A little thicker, so at the lock its dashes show on top of the solid path.
      gamma: { width: 0.032, color: PATH_COLORS.gamma, dashed: true },
    };
    for (const name of ['alpha', 'gamma'] as const) {
      const radius = this.traceCircles[name].radius;
      if (Math.abs(radius - this.builtRadii[name]) < 1e-4) continue;
      this.traceMeshes[name]?.dispose();
      const { width, color, dashed } = style[name];
      this.traceMeshes[name] =
        radius > 0.02
          ? createGpuMesh(gl, createTraceCircle(radius, width, color, { dashed }))
          : null;
      this.builtRadii[name] = radius;
    }
  }

  private draw(gl: WebGL2RenderingContext, viewProjection: mat4): void {
    this.viewProjection.set(viewProjection as ArrayLike<number>);
    clearStage(gl);
    const renderer = this.renderer;
    const gpu = this.gpu;
    if (!renderer || !gpu) return;
    this.rebuildRings(gl, gpu);
    this.rebuildTraces(gl);
    const active = this.highlighted();

    renderer.begin(viewProjection);
    renderer.draw(gpu.worldAxes);
    // The stand holds the outer ring's pins: it is placed as that ring's mount, unturned.
    renderer.draw(gpu.stand, this.mounts[0]);
    renderer.draw(gpu.airplane, this.frames[2]);
    for (const k of [0, 1, 2] as const) {
      // The ring being dragged or pointed at is drawn brighter.
      if (k === active) renderer.begin(viewProjection, { ambient: 0.75 });
      renderer.draw(gpu.rings[k] as GpuMesh, this.placed[k]);
      if (k === active) renderer.begin(viewProjection);
      renderer.draw(gpu.axes, this.placed[k], [0, 0, 0], RING_RADII[k] + 0.35);
    }
    if (active !== null) {
      // The ring a press would take (or being dragged, or the keys'): a dark outline, the back
      // faces of a fatter torus.
      renderer.begin(viewProjection, { ambient: 1 });
      gl.cullFace(gl.FRONT);
      renderer.draw(gpu.outlines[active] as GpuMesh, this.placed[active]);
      gl.cullFace(gl.BACK);
      renderer.begin(viewProjection);
    }
    if (this.traces) {
      const { alpha, gamma } = this.traceCircles;
      if (this.traceMeshes.alpha)
        renderer.draw(this.traceMeshes.alpha, alpha.rotation, alpha.centre);
      if (this.traceMeshes.gamma)
        renderer.draw(this.traceMeshes.gamma, gamma.rotation, gamma.centre);
      renderer.draw(gpu.marker, [0, 0, 0, 1], this.tip);
    }
    if (this.locked) {
      // The two rings turning about one line: an amber outline (the back faces of a fatter torus).
      renderer.begin(viewProjection, { ambient: 1 });
      gl.cullFace(gl.FRONT);
      renderer.draw(gpu.halos[0] as GpuMesh, this.placed[0]);
      renderer.draw(gpu.halos[2] as GpuMesh, this.placed[2]);
      gl.cullFace(gl.BACK);
    }
  }

  /* —— Pointer —— */

  private view(): View | null {
    const canvas = this.stage?.canvas;
    if (!canvas || canvas.clientWidth === 0 || canvas.clientHeight === 0) return null;
    return {
      viewProjection: this.viewProjection,
      width: canvas.clientWidth,
      height: canvas.clientHeight,
    };
  }

  private readonly ray = createRay();

  private ringShapes() {
    return ([0, 1, 2] as const).map((k) => ({
      orientation: this.placed[k],
      radius: RING_RADII[k],
      tube: TUBE,
    }));
  }

  /** The ring drawn outlined: the one dragged, else the one hovered, else the keys' when focused. */
  private highlighted(): RingIndex | null {
    return this.drag?.ring ?? this.hovered ?? (this.focused ? this.selected : null);
  }

  /** The ring under the pointer, with the grabbed point, or null. */
  private pick(event: PointerEvent): { ring: RingIndex; point: vec3; view: View } | null {
    const view = this.view();
    const canvas = this.stage?.canvas;
    if (!view || !canvas) return null;
    const box = canvas.getBoundingClientRect();
    if (!pointerRay(this.ray, view, event.clientX - box.left, event.clientY - box.top)) return null;
    const pixels = event.pointerType === 'mouse' ? SLACK.mouse : SLACK.touch;
    const slackPerDepth = (pixels * 2 * Math.tan(FIELD_OF_VIEW / 2)) / view.height;
    const picked = pickRing(this.ray, this.ringShapes(), slackPerDepth);
    return picked ? { ring: picked.index as RingIndex, point: picked.point, view } : null;
  }

  private onDown(event: PointerEvent): boolean {
    const picked = this.pick(event);
    const canvas = this.stage?.canvas;
    if (!picked || !canvas) return false;
    const axis = ringAxis(new Float64Array(3), this.frames, this.order, picked.ring);
    this.selected = picked.ring;
    this.drag = {
      ring: picked.ring,
      id: event.pointerId,
      start: this.angles[picked.ring] as number,
      motion: new RingDrag(axis, picked.point, RING_RADII[picked.ring], this.ray),
    };
    try {
      canvas.setPointerCapture(event.pointerId);
    } catch {
      // A pointer that is no longer active (or a synthetic one) cannot be captured: drag without.
    }
    canvas.style.cursor = 'grabbing';
    this.stage?.requestRender();
    return true;
  }

  private onMove(event: PointerEvent): void {
    const canvas = this.stage?.canvas;
    if (!canvas) return;
    if (!this.drag) {
      // Hovering: show which ring a press would take.
      if (event.pointerType !== 'mouse' || event.buttons !== 0) return;
      const picked = this.pick(event);
      this.setHovered(picked?.ring ?? null);
      return;
    }
    if (event.pointerId !== this.drag.id) return;
    const view = this.view();
    if (!view) return;
    const box = canvas.getBoundingClientRect();
    const x = event.clientX - box.left,
      y = event.clientY - box.top;
    if (!pointerRay(this.ray, view, x, y)) return;
    const swept = this.drag.motion.update(this.ray, x, y, view);
    const ring = this.drag.ring;
    let angle = wrapAngle(this.drag.start + swept);
    if (ring === 1) {
      const lock = nearestLockBeta(angle, this.order);
      if (Math.abs(angle - lock) < SNAP) angle = lock;
    }
    this.angles[ring] = angle;
    this.changed();
    this.options.onDrag([this.angles[0], this.angles[1], this.angles[2]] as Angles);
  }

  private onUp(event: PointerEvent): void {
    if (!this.drag || event.pointerId !== this.drag.id) return;
    this.drag = null;
    const canvas = this.stage?.canvas;
    if (canvas) canvas.style.cursor = this.hovered === null ? '' : 'grab';
    this.stage?.requestRender();
  }

  /** ←/→ turn the selected ring, ↑/↓ select the ring outside or inside it; the page keeps them. */
  private onKey(event: KeyboardEvent): void {
    if (this.drag || event.altKey || event.ctrlKey || event.metaKey) return;
    const step = event.shiftKey ? 10 * KEY_STEP : KEY_STEP;
    if (event.key === 'ArrowLeft' || event.key === 'ArrowRight') {
      const ring = this.selected;
      this.angles[ring] = wrapAngle(
        (this.angles[ring] as number) + (event.key === 'ArrowRight' ? step : -step),
      );
      this.changed();
      this.options.onDrag([this.angles[0], this.angles[1], this.angles[2]] as Angles);
    } else if (event.key === 'ArrowUp' || event.key === 'ArrowDown') {
      const next = this.selected + (event.key === 'ArrowDown' ? 1 : -1);
      this.selected = Math.max(0, Math.min(2, next)) as RingIndex;
      this.stage?.requestRender();
    } else return;
    event.preventDefault();
  }

  private setFocused(focused: boolean): void {
    this.focused = focused;
    this.stage?.requestRender();
  }

  private setHovered(ring: RingIndex | null): void {
    if (ring === this.hovered) return;
    this.hovered = ring;
    const canvas = this.stage?.canvas;
    if (canvas && !this.drag) canvas.style.cursor = ring === null ? '' : 'grab';
    this.stage?.requestRender();
  }

  /* —— Labels —— */

  private renderLabels(): void {
    if (!this.stage) return;
    // The world's axes in lower case, as the site writes them (upper case is the rings' own).
    const labels: StageLabel[] = (['x', 'y', 'z'] as const).map((letter, i) => ({
      text: letter,
      className: `world-axis axis-${letter}`,
      at: () => [0, 1, 2].map((k) => (k === i ? WORLD_AXIS_LENGTH * 1.06 : 0)) as unknown as Vec3,
    }));
    for (const k of [0, 1, 2] as const) {
      const letter = this.order[k] as 'X' | 'Y' | 'Z';
      const name = this.options.motionNames ? ` ${t(MOTION_NAMES[letter])}` : '';
      const phi = LABEL_AT[k];
      const reach = RING_RADII[k] + 0.2;
      const local: Vec3 = [reach * Math.cos(phi), reach * Math.sin(phi), 0];
      const at = new Float64Array(3);
      labels.push({
        text: `${RING_ANGLES[k]} (${letter})${name}`,
        className: `ring-label ring-${k + 1} axis-${letter.toLowerCase()}${this.locked && k !== 1 ? ' locked' : ''}`,
        at: () => rotateVec3(at, this.placed[k], local),
      });
    }
    this.stage.setLabels(labels);
  }

  /* —— Test hook —— */

  private testHook(): GimbalRigTestHook {
    return {
      ringHandle: (ring, turnRadians, phi = (65 * Math.PI) / 180) => {
        const view = this.view();
        if (!view) return null;
        const r = RING_RADII[ring];
        const local: Vec3 = [r * Math.cos(phi), r * Math.sin(phi), 0];
        const point = rotateVec3(new Float64Array(3), this.placed[ring], local);
        const axis = ringAxis(new Float64Array(3), this.frames, this.order, ring);
        const turn = new Float64Array(4);
        const s = Math.sin(turnRadians / 2);
        turn.set([axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(turnRadians / 2)]);
        rotateVec3(point, turn, point);
        const screen = new Float64Array(2);
        return projectPoint(screen, view, point)
          ? { x: screen[0] as number, y: screen[1] as number }
          : null;
      },
      pickAt: (x, y, pointerType = 'mouse') => {
        const box = this.stage?.canvas.getBoundingClientRect();
        if (!box) return null;
        const event = { clientX: box.left + x, clientY: box.top + y, pointerType };
        return this.pick(event as PointerEvent)?.ring ?? null;
      },
      highlighted: () => this.highlighted(),
      timeFrames: (count, rebuildTraces = false) => {
        const canvas = this.stage?.canvas;
        const gl = canvas?.getContext('webgl2');
        if (!gl) return NaN;
        const pixel = new Uint8Array(4);
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
        const start = performance.now();
        for (let i = 0; i < count; i++) {
          if (rebuildTraces) this.builtRadii = { alpha: -1, gamma: -1 };
          this.draw(gl, this.viewProjection);
          // readPixels waits for the frame (gl.finish does not, in Chromium).
          gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
        }
        return (performance.now() - start) / count;
      },
    };
  }
}
