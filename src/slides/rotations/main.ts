/**
 * "Rotações": an articulated arm of three joints, each with its own angle, and a camera
 * that orbits it. Every link is placed by the composition of the rotations below it.
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import { createGpuMesh, type GpuMesh } from '../../gl/buffers';
import { rotateVec3 } from '../../math/quat';
import { wrapAngle } from '../../math/euler';
import { MeshRenderer } from '../../gl/renderer';
import { h } from '../../ui/shell/dom';
import { formatNumber } from '../../ui/format/format';
import { heading, legend } from '../../ui/shell/localized';
import { onPreferencesChange } from '../../ui/shell/preferences';
import { mountSlide } from '../../ui/shell/shell';
import { axisLabels, createStage } from '../../ui/scene/stage';
import { t } from '../../ui/shell/strings';
import { angle, boolean, defineState } from '../../ui/demo/url-state';
import { bindUrlState } from '../../ui/demo/demo-state';
import { AngleSlider } from '../../ui/widgets/angle-slider';
import { PlayPause, Toggle } from '../../ui/widgets/controls';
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

mountSlide((context) => {
  const url = bindUrlState(STATE, context);
  const values = url.values;
  const meshes = armMeshes();
  let gpu: Record<keyof typeof meshes, GpuMesh> | undefined;
  let renderer: MeshRenderer | undefined;

  const stage = createStage(
    context.stage,
    {
      pt: 'Braço robótico de três juntas, visto por uma câmera que orbita ao redor dele.',
      en: 'A robot arm with three joints, seen by a camera that orbits around it.',
    },
    {
      setup(gl) {
        renderer = new MeshRenderer(gl);
        gpu = Object.fromEntries(
          Object.entries(meshes).map(([name, mesh]) => [name, createGpuMesh(gl, mesh)]),
        ) as Record<keyof typeof meshes, GpuMesh>;
      },
      draw(gl, _frame, viewProjection) {
        gl.clearColor(0.97, 0.965, 0.95, 1);
        gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
        if (!renderer || !gpu) return;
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
      teardown() {
        renderer?.dispose();
        if (gpu) for (const mesh of Object.values(gpu)) mesh.dispose();
      },
    },
    { azimuth: values.az, elevation: values.el, distance: 4.6, target: [0.2, 0, 0.55] },
  );

  stage?.setLabels(axisLabels(0.8, WORLD_AXES_AT));
  const readout = new QuaternionReadout();
  const tipText = h('p', { className: 'readout-line' });
  const composition = h('p', { className: 'readout-line formula-line' });
  /** `speak`: tell screen readers too (not at every frame of an animation). */
  const updateReadouts = (speak = true) => {
    const pose = armPose([values.j1, values.j2, values.j3]);
    readout.set(pose.frames[2]);
    // The fingertips: the end of the forearm plus the fingers' length, along the forearm.
    const reach = rotateVec3(new Float64Array(3), pose.frames[2], [FINGER_LENGTH, 0, 0]);
    const end = pose.joints[2];
    const tip = [
      end[0] + (reach[0] as number),
      end[1] + (reach[1] as number),
      end[2] + (reach[2] as number),
    ];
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
    if (speak) context.announce(`${tipText.textContent}. ${readout.summary()}`);
  };

  const changed = () => {
    updateReadouts();
    url.save();
    stage?.requestRender();
  };
  const sliders = [
    new AngleSlider({
      label: { pt: 'Junta 1: base (em torno de z)', en: 'Joint 1: base (about z)' },
      axis: 'z',
      minRadians: -Math.PI,
      maxRadians: Math.PI,
      valueRadians: values.j1,
      onInput: (v) => ((values.j1 = v), changed()),
    }),
    new AngleSlider({
      label: { pt: 'Junta 2: ombro (em torno do seu y)', en: 'Joint 2: shoulder (about its y)' },
      axis: 'y',
      minRadians: degToRad(-90),
      maxRadians: degToRad(90),
      valueRadians: values.j2,
      onInput: (v) => ((values.j2 = v), changed()),
    }),
    new AngleSlider({
      label: { pt: 'Junta 3: cotovelo (em torno do seu y)', en: 'Joint 3: elbow (about its y)' },
      axis: 'y',
      minRadians: degToRad(-150),
      maxRadians: degToRad(150),
      valueRadians: values.j3,
      onInput: (v) => ((values.j3 = v), changed()),
    }),
  ];
  const cameraSliders = [
    new AngleSlider({
      label: { pt: 'Câmera: azimute', en: 'Camera: azimuth' },
      minRadians: -Math.PI,
      maxRadians: Math.PI,
      valueRadians: values.az,
      onInput: (v) => {
        values.az = v;
        if (stage) stage.camera.azimuth = v;
        changed();
      },
    }),
    new AngleSlider({
      label: { pt: 'Câmera: elevação', en: 'Camera: elevation' },
      minRadians: degToRad(-85),
      maxRadians: degToRad(85),
      valueRadians: values.el,
      onInput: (v) => {
        values.el = v;
        if (stage) stage.camera.elevation = v;
        changed();
      },
    }),
  ];
  if (stage) {
    stage.onCameraChange = () => {
      values.az = stage.camera.azimuth;
      values.el = stage.camera.elevation;
      cameraSliders[0]?.set(values.az);
      cameraSliders[1]?.set(values.el);
      url.save();
    };
  }
  const frames = new Toggle(
    { pt: 'Mostrar o referencial de cada junta', en: 'Show each joint’s frame' },
    values.frames,
    (on) => {
      values.frames = on;
      changed();
    },
  );

  // Play: the joints sway on their own until paused (never starts by itself).
  let animation = 0;
  let start = 0;
  const from = { j1: 0, j2: 0, j3: 0 };
  const step = (time: number) => {
    if (!start) start = time;
    const s = (time - start) / 1000;
    values.j1 = wrapAngle(from.j1 + degToRad(40) * Math.sin(0.6 * s));
    values.j2 = Math.max(
      degToRad(-90),
      Math.min(degToRad(90), from.j2 + degToRad(25) * Math.sin(0.9 * s)),
    );
    values.j3 = Math.max(
      degToRad(-150),
      Math.min(degToRad(150), from.j3 + degToRad(35) * Math.sin(1.3 * s)),
    );
    sliders[0]?.set(values.j1);
    sliders[1]?.set(values.j2);
    sliders[2]?.set(values.j3);
    updateReadouts(false);
    stage?.requestRender();
    animation = requestAnimationFrame(step);
  };
  const play = new PlayPause((playing) => {
    cancelAnimationFrame(animation);
    if (playing) {
      Object.assign(from, { j1: values.j1, j2: values.j2, j3: values.j3 });
      start = 0;
      animation = requestAnimationFrame(step);
    } else {
      url.save();
      updateReadouts();
    }
  });

  context.controls.append(
    h('fieldset', {}, legend({ pt: 'Juntas', en: 'Joints' }), ...sliders.map((s) => s.element)),
    h(
      'fieldset',
      {},
      legend({ pt: 'Câmera', en: 'Camera' }),
      ...cameraSliders.map((s) => s.element),
    ),
    h('div', { className: 'button-row' }, play.element, frames.element),
  );
  context.readouts.append(
    heading({ pt: 'Orientação da ferramenta', en: 'Tool orientation' }),
    readout.element,
    composition,
    tipText,
  );
  updateReadouts();
  // The lines written here follow the language and the units like the widgets do.
  onPreferencesChange(() => updateReadouts(false));

  return {
    dispose() {
      cancelAnimationFrame(animation);
      stage?.dispose();
      for (const widget of [...sliders, ...cameraSliders, frames, play, readout]) widget.dispose();
    },
  };
});
