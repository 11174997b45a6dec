/**
 * "Rotações": an articulated arm of three joints, each with its own angle, and a camera
 * that orbits it. Every link is placed by the composition of the rotations below it.
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import { createGpuMesh, type GpuMesh } from '../../gl/buffers';
import { rotateVec3 } from '../../math/quat';
import { wrapAngle } from '../../math/euler';
import type { mat4 } from 'gl-matrix';
import type { FrameInfo } from '../../gl/frame';
import { MeshRenderer } from '../../gl/renderer';
import { withResources } from '../../gl/resources';
import { h } from '../../ui/shell/dom';
import { formatNumber } from '../../ui/format/format';
import { fieldset, heading } from '../../ui/shell/localized';
import { axisLabels, clearStage, createStage } from '../../ui/scene/stage';
import { t } from '../../ui/shell/strings';
import { angle, boolean, defineState } from '../../ui/demo/url-state';
import { mountDemo, type Animation } from '../../ui/demo/runtime';
import { angleSliderFor } from '../../ui/widgets/angle-slider';
import { PlayPause, toggleFor } from '../../ui/widgets/controls';
import { QuaternionReadout } from '../../ui/widgets/readouts';
import { armMeshes, armPose, FINGER_LENGTH } from './arm';

/** Where the world's axes stand, on the floor beside the arm. */
const WORLD_AXES_AT = [-1.1, -1.3, 0] as const;

const STATE = defineState({
  j1: angle({ default: degToRad(30), min: -Math.PI, max: Math.PI }),
  j2: angle({ default: degToRad(-40), min: degToRad(-90), max: degToRad(90) }),
  j3: angle({ default: degToRad(60), min: degToRad(-150), max: degToRad(150) }),
  az: angle({ default: degToRad(-35), min: -Math.PI, max: Math.PI }),
  el: angle({ default: degToRad(25), min: degToRad(-85), max: degToRad(85) }),
  frames: boolean({ default: true }),
});

mountDemo(STATE, (demo) => {
  const { context, values } = demo;
  const meshes = armMeshes();
  const stage = demo.view(
    createStage(
      context.stage,
      {
        pt: 'Braço robótico de três juntas, visto por uma câmera que orbita ao redor dele.',
        en: 'A robot arm with three joints, seen by a camera that orbits around it.',
      },
      withResources(
        (gl) => ({
          renderer: new MeshRenderer(gl),
          gpu: Object.fromEntries(
            Object.entries(meshes).map(([name, mesh]) => [name, createGpuMesh(gl, mesh)]),
          ) as Record<keyof typeof meshes, GpuMesh>,
        }),
        (gl, { renderer, gpu }, _frame: FrameInfo, viewProjection: mat4) => {
          clearStage(gl);
          const pose = armPose([values.j1, values.j2, values.j3]);
          const [q1, q2, q3] = pose.frames;
          const [shoulder, elbow, tip] = pose.joints;
          renderer.begin(viewProjection);
          renderer.draw(gpu.grid);
          renderer.draw(gpu.worldAxes, [0, 0, 0, 1], WORLD_AXES_AT);
          renderer.draw(gpu.base, q1);
          renderer.draw(gpu.joint, q1, shoulder);
          renderer.draw(gpu.upper, q2, shoulder);
          renderer.draw(gpu.joint, q2, elbow, 0.85);
          renderer.draw(gpu.fore, q3, elbow);
          renderer.draw(gpu.tool, q3, tip);
          if (values.frames) {
            renderer.draw(gpu.axes, q1, shoulder);
            renderer.draw(gpu.axes, q2, elbow, 0.8);
            renderer.draw(gpu.axes, q3, tip, 0.7);
          }
        },
      ),
      { azimuth: values.az, elevation: values.el, distance: 4.6, target: [0.2, 0, 0.55] },
    ),
  );
  stage?.setLabels(axisLabels(0.8, WORLD_AXES_AT));

  const joints = [
    angleSliderFor(demo, 'j1', {
      label: { pt: 'Junta 1: base (em torno de z)', en: 'Joint 1: base (about z)' },
      axis: 'z',
    }),
    angleSliderFor(demo, 'j2', {
      label: { pt: 'Junta 2: ombro (em torno do seu y)', en: 'Joint 2: shoulder (about its y)' },
      axis: 'y',
    }),
    angleSliderFor(demo, 'j3', {
      label: { pt: 'Junta 3: cotovelo (em torno do seu y)', en: 'Joint 3: elbow (about its y)' },
      axis: 'y',
    }),
  ];
  const camera = [
    angleSliderFor(demo, 'az', { label: { pt: 'Câmera: azimute', en: 'Camera: azimuth' } }),
    angleSliderFor(demo, 'el', { label: { pt: 'Câmera: elevação', en: 'Camera: elevation' } }),
  ];
  if (stage) {
    stage.onCameraChange = () => demo.set({ az: stage.camera.azimuth, el: stage.camera.elevation });
  }
  const frames = toggleFor(demo, 'frames', {
    pt: 'Mostrar o referencial de cada junta',
    en: 'Show each joint’s frame',
  });

  // Play: the joints sway on their own until paused (never starts by itself).
  let sway: Animation | null = null;
  const play = demo.own(
    new PlayPause((playing) => {
      sway?.stop();
      if (!playing) return;
      const from = { j1: values.j1, j2: values.j2, j3: values.j3 };
      sway = demo.animate((elapsed) => {
        const s = elapsed / 1000;
        demo.set(
          {
            j1: wrapAngle(from.j1 + degToRad(40) * Math.sin(0.6 * s)),
            j2: clamp(from.j2 + degToRad(25) * Math.sin(0.9 * s), demo.range('j2')),
            j3: clamp(from.j3 + degToRad(35) * Math.sin(1.3 * s), demo.range('j3')),
          },
          { settled: false },
        );
      });
    }),
  );

  context.controls.append(
    fieldset({ pt: 'Juntas', en: 'Joints' }, ...joints.map((s) => s.element)),
    fieldset({ pt: 'Câmera', en: 'Camera' }, ...camera.map((s) => s.element)),
    h('div', { className: 'button-row' }, play.element, frames.element),
  );
  const readout = demo.own(new QuaternionReadout());
  const tipText = h('p', { className: 'readout-line' });
  const composition = h('p', { className: 'readout-line formula-line' });
  context.readouts.append(
    heading({ pt: 'Orientação da ferramenta', en: 'Tool orientation' }),
    readout.element,
    composition,
    tipText,
  );

  return {
    render({ settled }) {
      if (stage) {
        stage.camera.azimuth = values.az;
        stage.camera.elevation = values.el;
      }
      const pose = armPose([values.j1, values.j2, values.j3]);
      readout.set(pose.frames[2]);
      // The fingertips: the end of the forearm plus the fingers' length, along the forearm.
      const reach = rotateVec3(new Float64Array(3), pose.frames[2], [FINGER_LENGTH, 0, 0]);
      const end = pose.joints[2];
      const tip = [0, 1, 2].map((i) => (end[i] as number) + (reach[i] as number));
      tipText.textContent = t(
        { pt: 'Ponta da ferramenta: ({x}; {y}; {z})', en: 'Tool tip: ({x}, {y}, {z})' },
        {
          x: formatNumber(tip[0] as number, 2),
          y: formatNumber(tip[1] as number, 2),
          z: formatNumber(tip[2] as number, 2),
        },
      );
      composition.textContent = t({
        pt: 'Orientação da ferramenta: q = q₁ q₂ q₃, o produto dos quatérnios das três juntas (a da base à esquerda); q0…q3 acima são as componentes de q.',
        en: 'Tool orientation: q = q₁ q₂ q₃, the product of the three joints’ quaternions (the base’s leftmost); q0…q3 above are the components of q.',
      });
      if (settled) context.announce(`${tipText.textContent}. ${readout.summary()}`);
    },
  };
});

function clamp(x: number, range: { readonly min: number; readonly max: number }): number {
  return Math.max(range.min, Math.min(range.max, x));
}
