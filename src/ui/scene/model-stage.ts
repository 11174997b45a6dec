/**
 * A stage of one or more models side by side (airplanes or lettered cubes), each with its world
 * axes, an optional axis of rotation drawn through it and a name above it. The models stand along
 * the camera's right, so they stay side by side as the camera orbits. For the slides that compare
 * rotations (pq beside qp, p beside q).
 */
import { degToRad } from '../../math/angle';
import type { ReadonlyQuat, ReadonlyVec3 } from 'gl-matrix';
import { createGpuMesh, type GpuMesh } from '../../gl/buffers';
import { createAirplane, createArrow, createAxisLines, createCube } from '../../gl/geometry';
import { MeshRenderer } from '../../gl/renderer';
import { greatCircleRotation } from '../../math/sphere';
import { normalizeQuat } from '../../math/quat';
import { AXIS_ARROW } from './sphere-scene';
import { clearStage, createStage, type OrbitCamera, type Stage, type StageLabel } from './stage';
import type { Bilingual } from '../shell/strings';

export interface StageModel {
  readonly mesh: 'airplane' | 'cube';
  /** Its rotation: any non-zero quaternion, drawn normalized (zero draws the identity). */
  rotation(): ReadonlyQuat;
  /** The name shown above it. */
  label(): string;
  /** A unit axis drawn through it, or null for none. */
  axis?(): ReadonlyVec3 | null;
  /** Its size relative to the others (default 1): a model shrunk by a non-unit quaternion. */
  scale?(): number;
}

export interface ModelStageOptions {
  /** Distance between neighbouring models' centres. */
  readonly spacing?: number;
  /** Half the length of the world axes' lines drawn at each model. */
  readonly axisLength?: number;
  readonly camera?: Partial<OrbitCamera>;
}

export interface ModelStage {
  readonly stage: Stage | null;
  /** Redraws, re-reading the models' rotations, axes and labels. */
  refresh(): void;
  /** The same as `refresh` (so that a demo can own the stage as a view). */
  requestRender(): void;
  dispose(): void;
}

const LETTERS = ['x', 'y', 'z'] as const;

export function createModelStage(
  host: HTMLElement,
  description: Bilingual,
  models: readonly StageModel[],
  { spacing = 3.2, axisLength = 1.25, camera = {} }: ModelStageOptions = {},
): ModelStage {
  let renderer: MeshRenderer | undefined;
  let airplane: GpuMesh | undefined;
  let cube: GpuMesh | undefined;
  let worldAxes: GpuMesh | undefined;
  let arrow: GpuMesh | undefined;
  const centres = models.map(() => [0, 0, 0] as [number, number, number]);
  const rotation = new Float64Array(4);
  const arrowTurn = new Float64Array(4);
  const stage = createStage(
    host,
    description,
    {
      setup(gl) {
        renderer = new MeshRenderer(gl);
        airplane = createGpuMesh(gl, createAirplane());
        cube = createGpuMesh(gl, createCube(1.1));
        worldAxes = createGpuMesh(gl, createAxisLines(axisLength));
        arrow = createGpuMesh(
          gl,
          createArrow(2 * axisLength + 0.3, AXIS_ARROW, {
            shaftRadius: 0.025,
            headRadius: 0.08,
            headLength: 0.26,
          }),
        );
      },
      draw(gl, _frame, viewProjection) {
        clearStage(gl);
        if (!renderer || !airplane || !cube || !worldAxes || !arrow) return;
        placeCentres();
        renderer.begin(viewProjection);
        models.forEach((model, i) => {
          const centre = centres[i] as [number, number, number];
          normalizeQuat(rotation, model.rotation());
          renderer?.draw(
            model.mesh === 'cube' ? (cube as GpuMesh) : (airplane as GpuMesh),
            rotation,
            centre,
            0.9 * (model.scale?.() ?? 1),
          );
          const axis = model.axis?.();
          if (!axis) return;
          greatCircleRotation(arrowTurn, [0, 0, 1], axis);
          const reach = axisLength + 0.15;
          renderer?.draw(arrow as GpuMesh, arrowTurn, [
            centre[0] - reach * axis[0],
            centre[1] - reach * axis[1],
            centre[2] - reach * axis[2],
          ]);
        });
        renderer.begin(viewProjection, { ambient: 0.6 });
        for (const centre of centres) renderer.draw(worldAxes, [0, 0, 0, 1], centre);
      },
      teardown() {
        renderer?.dispose();
        airplane?.dispose();
        cube?.dispose();
        worldAxes?.dispose();
        arrow?.dispose();
      },
    },
    {
      azimuth: degToRad(-60),
      elevation: degToRad(22),
      distance: 3.8 + 2.2 * models.length,
      target: [0, 0, 0],
      ...camera,
    },
  );

  /** Centred on the origin, one `spacing` apart along the camera's right. */
  function placeCentres(): void {
    const azimuth = stage?.camera.azimuth ?? 0;
    const right = [-Math.sin(azimuth), Math.cos(azimuth)] as const;
    centres.forEach((centre, i) => {
      const offset = (i - (models.length - 1) / 2) * spacing;
      centre[0] = offset * right[0];
      centre[1] = offset * right[1];
      centre[2] = 0;
    });
  }

  const labels = (): StageLabel[] =>
    models.flatMap((model, i) => [
      {
        text: model.label(),
        className: 'panel-label',
        at: () => {
          const c = centres[i] as [number, number, number];
          return [c[0], c[1], c[2] + axisLength + 0.7];
        },
      },
      ...LETTERS.map((letter, k) => ({
        text: letter,
        className: `axis-${letter} faint`,
        at: (): [number, number, number] => {
          const c = centres[i] as [number, number, number];
          const reach = axisLength * 1.12;
          return [
            c[0] + (k === 0 ? reach : 0),
            c[1] + (k === 1 ? reach : 0),
            c[2] + (k === 2 ? reach : 0),
          ];
        },
      })),
    ]);
  let shown = '';
  const refresh = () => {
    // The labels are rebuilt only when their text changes (they are positioned at every frame).
    const text = models.map((m) => m.label()).join('\u0000');
    if (text !== shown) {
      shown = text;
      stage?.setLabels(labels());
    }
    stage?.requestRender();
  };
  refresh();
  return {
    stage,
    refresh,
    requestRender: refresh,
    dispose: () => stage?.dispose(),
  };
}
