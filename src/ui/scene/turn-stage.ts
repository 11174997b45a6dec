/**
 * A stage with one or more models side by side in one WebGL context (one context per demo), each
 * with its own orientation, the world's axes through its centre, optionally its own body axes, and
 * a cue for the turn it is making: the axis as a thick arrow, the plane of the turn as a ring, and
 * two cones on the ring pointing the way it turns. Labels name the models and the axes.
 */
import type { quat, ReadonlyVec3, vec3 } from 'gl-matrix';
import { createGpuMesh, type GpuMesh } from '../../gl/buffers';
import {
  AXIS_COLORS,
  createAirplane,
  createArrow,
  createAxes,
  createAxisLines,
  createCube,
  createTorus,
} from '../../gl/geometry';
import { MeshRenderer } from '../../gl/renderer';
import { greatCircleRotation } from '../../math/sphere';
import { rotateVec3 } from '../../math/quat';
import { type AxisIndex } from '../../math/euler';
import type { Bilingual } from '../shell/bilingual';
import { h } from '../shell/dom';
import { onPreferencesChange } from '../shell/preferences';
import { t } from '../shell/strings';
import { clearStage, createStage, type OrbitCamera, type Stage, type StageLabel } from './stage';

export type ModelKind = 'cube' | 'airplane';

/** The turn a model is making: about `direction` (unit, world coordinates). */
export interface TurnCue {
  readonly direction: ReadonlyVec3;
  /** Which coordinate axis it is (for its colour). */
  readonly axis: AxisIndex;
  /** +1 counter-clockwise seen from the arrow's tip (a positive angle), −1 the other way. */
  readonly sense: 1 | -1;
  /** Its label, e.g. "y" for the world's y or "y′" for the body's. */
  readonly label: string;
}

export interface ModelSlot {
  readonly position: ReadonlyVec3;
  /** The model's orientation; the demo writes into it, then calls `update`. */
  readonly orientation: Float64Array;
  /** Drawn above the model. */
  title: string;
  turning: TurnCue | null;
}

export interface TurnStageOptions {
  /** What the canvas shows, for screen readers. */
  readonly label: Bilingual;
  readonly positions: readonly ReadonlyVec3[];
  readonly model: ModelKind;
  readonly camera: OrbitCamera;
  /** Half the length of each model's world-axis lines (the turn arrow is a little longer). */
  readonly reach: number;
  /** Draw each model's own axes, turning with it (labelled x′, y′, z′). */
  readonly bodyAxes?: boolean;
  /** The airplane's scale (the cube is sized from `reach`). */
  readonly airplaneScale?: number;
  /** Where each title sits above (or, negative, below) its model, in units of `reach`. */
  readonly titleHeight?: number;
}

export interface TurnStage {
  readonly stage: Stage | null;
  readonly slots: readonly ModelSlot[];
  setModel(kind: ModelKind): void;
  /** Call after changing slots: redraws, and relabels if a label's text changed. */
  update(): void;
  dispose(): void;
}

/** Two positions `gap` apart along the camera's right for the given azimuth (A left, B right). */
export function sideBySide(gap: number, azimuth: number): [ReadonlyVec3, ReadonlyVec3] {
  const right = [-Math.sin(azimuth), Math.cos(azimuth)] as const;
  const d = gap / 2;
  return [
    [-d * right[0], -d * right[1], 0],
    [d * right[0], d * right[1], 0],
  ];
}

const Z: ReadonlyVec3 = [0, 0, 1];
const BASIS: readonly ReadonlyVec3[] = [
  [1, 0, 0],
  [0, 1, 0],
  [0, 0, 1],
];

export function createTurnStage(host: HTMLElement, options: TurnStageOptions): TurnStage {
  const { reach } = options;
  const arrowReach = reach * 1.12;
  const ringRadius = reach * 0.78;
  const coneLength = reach * 0.2;
  const bodyLength = reach * 0.92;
  let kind = options.model;
  const slots: ModelSlot[] = options.positions.map((position) => ({
    position,
    orientation: Float64Array.of(0, 0, 0, 1),
    title: '',
    turning: null,
  }));

  let renderer: MeshRenderer | undefined;
  let gpu:
    | {
        cube: GpuMesh;
        airplane: GpuMesh;
        lines: GpuMesh;
        body: GpuMesh;
        arrows: GpuMesh[];
        rings: GpuMesh[];
        cones: GpuMesh[];
      }
    | undefined;
  const cueRotation: quat = new Float64Array(4);
  const cueAt = new Float64Array(3);
  const tangent = new Float64Array(3);
  const across = new Float64Array(3);
  const view = new Float64Array(3);

  const stage = createStage(
    host,
    options.label,
    {
      setup(gl) {
        renderer = new MeshRenderer(gl);
        gpu = {
          cube: createGpuMesh(gl, createCube(reach * 0.85)),
          airplane: createGpuMesh(gl, createAirplane()),
          lines: createGpuMesh(gl, createAxisLines(reach)),
          body: createGpuMesh(gl, createAxes(bodyLength)),
          arrows: AXIS_COLORS.map((color) =>
            createGpuMesh(
              gl,
              createArrow(2 * arrowReach, color, {
                shaftRadius: reach * 0.028,
                headRadius: reach * 0.075,
                headLength: reach * 0.2,
              }),
            ),
          ),
          rings: AXIS_COLORS.map((color) =>
            createGpuMesh(gl, createTorus(ringRadius, reach * 0.018, color, 40, 5)),
          ),
          cones: AXIS_COLORS.map((color) =>
            createGpuMesh(
              gl,
              createArrow(coneLength, color, {
                shaftRadius: 0,
                headRadius: reach * 0.07,
                headLength: coneLength,
              }),
            ),
          ),
        };
      },
      draw(gl, _frame, viewProjection) {
        clearStage(gl);
        if (!renderer || !gpu) return;
        renderer.begin(viewProjection);
        for (const slot of slots) {
          renderer.draw(gpu.lines, undefined, slot.position);
          if (kind === 'cube') renderer.draw(gpu.cube, slot.orientation, slot.position);
          else
            renderer.draw(
              gpu.airplane,
              slot.orientation,
              slot.position,
              options.airplaneScale ?? reach / 1.6,
            );
          if (options.bodyAxes) renderer.draw(gpu.body, slot.orientation, slot.position);
          if (slot.turning) drawCue(slot.position, slot.turning);
        }
      },
      teardown() {
        renderer?.dispose();
        if (!gpu) return;
        for (const mesh of [gpu.cube, gpu.airplane, gpu.lines, gpu.body]) mesh.dispose();
        for (const mesh of [...gpu.arrows, ...gpu.rings, ...gpu.cones]) mesh.dispose();
      },
    },
    options.camera,
  );

  /** The turn's axis as a thick arrow through the centre, its ring, and two cones on the ring. */
  function drawCue(at: ReadonlyVec3, cue: TurnCue): void {
    if (!renderer || !gpu) return;
    const d = cue.direction;
    greatCircleRotation(cueRotation, Z, d);
    for (let i = 0; i < 3; i++) cueAt[i] = (at[i] as number) - arrowReach * (d[i] as number);
    renderer.draw(gpu.arrows[cue.axis] as GpuMesh, cueRotation, cueAt);
    renderer.draw(gpu.rings[cue.axis] as GpuMesh, cueRotation, at);
    // The cones sit where the ring is seen edge-on least: across both the axis and the view.
    const camera = options.camera;
    const c = Math.cos(camera.elevation);
    view[0] = c * Math.cos(camera.azimuth);
    view[1] = c * Math.sin(camera.azimuth);
    view[2] = Math.sin(camera.elevation);
    cross(across, d, view);
    if (Math.hypot(across[0] as number, across[1] as number, across[2] as number) < 1e-3)
      cross(
        across,
        d,
        Math.abs(d[0]) < 0.9 ? (BASIS[0] as ReadonlyVec3) : (BASIS[1] as ReadonlyVec3),
      );
    normalize(across);
    for (const side of [1, -1]) {
      // Counter-clockwise about d: the tangent at the point r·u is d × u.
      cross(tangent, d, across);
      for (let i = 0; i < 3; i++) tangent[i] = (tangent[i] as number) * side * cue.sense;
      greatCircleRotation(cueRotation, Z, tangent);
      for (let i = 0; i < 3; i++)
        cueAt[i] =
          (at[i] as number) +
          side * ringRadius * (across[i] as number) -
          (coneLength / 2) * (tangent[i] as number);
      renderer.draw(gpu.cones[cue.axis] as GpuMesh, cueRotation, cueAt);
    }
  }

  const tip = new Float64Array(3);
  const pointAt = (origin: ReadonlyVec3, v: ReadonlyVec3, length: number): vec3 => [
    (origin[0] as number) + length * (v[0] as number),
    (origin[1] as number) + length * (v[1] as number),
    (origin[2] as number) + length * (v[2] as number),
  ];
  let labelKey = '';
  function labels(): StageLabel[] {
    const list: StageLabel[] = [];
    for (const slot of slots) {
      if (slot.title)
        list.push({
          text: slot.title,
          className: 'slot-title',
          at: () => pointAt(slot.position, Z, reach * (options.titleHeight ?? 1.55)),
        });
      const cue = slot.turning;
      // The axis being turned about is named by the cue's label, not twice.
      const named = (i: number, body: boolean) =>
        cue !== null && cue.axis === i && cue.label.endsWith('′') === body;
      BASIS.forEach((e, i) => {
        if (named(i, false)) return;
        list.push({
          text: 'xyz'[i] as string,
          className: `axis-${'xyz'[i]} faint`,
          at: () => pointAt(slot.position, e, reach * 1.07),
        });
      });
      if (options.bodyAxes)
        BASIS.forEach((e, i) => {
          if (named(i, true)) return;
          list.push({
            text: `${'xyz'[i]}′`,
            className: `axis-${'xyz'[i]}`,
            at: () =>
              pointAt(slot.position, rotateVec3(tip, slot.orientation, e), bodyLength * 1.12),
          });
        });
      if (cue)
        list.push({
          text: cue.label,
          className: `axis-${'xyz'[cue.axis]} turning`,
          // Read at every frame: the cue is replaced as the turn goes, its label kept. It names
          // the line, so it goes to whichever end points away from the other models (side by
          // side, two arrows may point at each other); the cones on the ring give the sense.
          at: () => {
            const d = slot.turning?.direction ?? Z;
            const p = slot.position;
            const inward = p[0] * d[0] + p[1] * d[1] + p[2] * d[2] < -1e-9;
            return pointAt(p, d, (inward ? -1 : 1) * arrowReach * 1.12);
          },
        });
    }
    return list;
  }

  const viewButtons = stage ? orbitButtons(host, stage) : null;

  return {
    stage,
    slots,
    setModel(next) {
      kind = next;
      stage?.requestRender();
    },
    update() {
      const key = slots
        .map((s) => `${s.title}|${s.turning ? `${s.turning.label}${s.turning.axis}` : ''}`)
        .join('/');
      if (key !== labelKey) {
        labelKey = key;
        stage?.setLabels(labels());
      }
      stage?.requestRender();
    },
    dispose() {
      viewButtons?.();
      stage?.dispose();
    },
  };
}

function cross(out: Float64Array, a: ReadonlyVec3, b: ReadonlyVec3): Float64Array {
  const x = a[1] * b[2] - a[2] * b[1];
  const y = a[2] * b[0] - a[0] * b[2];
  const z = a[0] * b[1] - a[1] * b[0];
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return out;
}

function normalize(v: Float64Array): void {
  const length = Math.hypot(v[0] as number, v[1] as number, v[2] as number) || 1;
  for (let i = 0; i < 3; i++) v[i] = (v[i] as number) / length;
}

const ORBIT_STEP = (15 * Math.PI) / 180;
const MAX_ELEVATION = (85 * Math.PI) / 180;

/**
 * Buttons that orbit the camera as dragging does, for keyboards (and for a teacher at a
 * projector), and one that goes back to the first view. Returns their clean-up.
 */
function orbitButtons(host: HTMLElement, stage: Stage): () => void {
  const camera = stage.camera;
  const initial = { azimuth: camera.azimuth, elevation: camera.elevation };
  const move = (azimuth: number, elevation: number) => () => {
    camera.azimuth += azimuth;
    camera.elevation = Math.max(
      -MAX_ELEVATION,
      Math.min(MAX_ELEVATION, camera.elevation + elevation),
    );
    stage.requestRender();
  };
  const buttons: { text: string; label: Bilingual; action: () => void }[] = [
    {
      text: '◀',
      label: { pt: 'Girar a vista para a esquerda', en: 'Orbit the view left' },
      action: move(-ORBIT_STEP, 0),
    },
    {
      text: '▶',
      label: { pt: 'Girar a vista para a direita', en: 'Orbit the view right' },
      action: move(ORBIT_STEP, 0),
    },
    {
      text: '▲',
      label: { pt: 'Ver mais de cima', en: 'View from higher up' },
      action: move(0, ORBIT_STEP),
    },
    {
      text: '▼',
      label: { pt: 'Ver mais de baixo', en: 'View from lower down' },
      action: move(0, -ORBIT_STEP),
    },
    {
      text: '',
      label: { pt: 'Vista inicial', en: 'First view' },
      action: () => {
        camera.azimuth = initial.azimuth;
        camera.elevation = initial.elevation;
        stage.requestRender();
      },
    },
  ];
  const elements = buttons.map(({ text, action }) => {
    const element = h('button', { type: 'button' }, text);
    element.addEventListener('click', action);
    return element;
  });
  const row = h('div', { className: 'button-row view-buttons', role: 'group' }, ...elements);
  const render = () => {
    row.setAttribute('aria-label', t({ pt: 'Vista', en: 'View' }));
    buttons.forEach(({ text, label }, i) => {
      const element = elements[i] as HTMLButtonElement;
      element.title = t(label);
      if (text) element.setAttribute('aria-label', t(label));
      else element.textContent = t(label);
    });
  };
  render();
  host.append(row);
  const unsubscribe = onPreferencesChange(render);
  return () => {
    unsubscribe();
    row.remove();
  };
}
