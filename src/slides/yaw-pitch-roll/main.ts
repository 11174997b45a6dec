/**
 * "Guinada, arfagem e rolagem": the airplane's three axes and the gimbal that realises an
 * Euler sequence, three nested rings, each in its axis's colour (X red, Y green, Z blue: for the
 * aircraft sequence ZYX yaw is blue and roll red, the other way round from the lecture's figure,
 * which colours them RGB = yaw, pitch, roll). Every ring turns by dragging it, by its slider or by the slider's keys; any of the 12
 * intrinsic sequences can be mounted.
 */
import { degToRad } from '../../math/angle';
import 'katex/dist/katex.min.css';
import { rotateVec3 } from '../../math/quat';
import { mountDemo } from '../../ui/demo/runtime';
import { h } from '../../ui/shell/dom';
import { formatNumber } from '../../ui/format/format';
import { GimbalDemo, gimbalFields } from '../../ui/scene/gimbal-demo';
import { t } from '../../ui/shell/strings';
import { defineState } from '../../ui/demo/url-state';

const STATE = defineState(
  gimbalFields({ seq: 'ZYX', alpha: degToRad(30), beta: degToRad(-20), gamma: degToRad(15) }),
);

mountDemo(STATE, (demo) => {
  const { context } = demo;
  const nose = h('p', { className: 'readout-line' });
  const nosePoint = new Float64Array(3);
  const gimbal = new GimbalDemo(demo, {
    label: {
      pt: 'Um avião preso a três anéis encaixados um no outro (um cardã), cada anel na cor do eixo em torno do qual gira: X vermelho, Y verde, Z azul.',
      en: 'An airplane held by three rings nested one in another (a gimbal), each ring in the colour of the axis it turns about: X red, Y green, Z blue.',
    },
    motionNames: true,
  });
  gimbal.orientationReadout.append(nose);
  context.controls.append(gimbal.sequenceControl, gimbal.ringControls, gimbal.buttons);
  context.readouts.append(gimbal.orientationReadout, gimbal.lockReadout);

  return {
    render(info) {
      gimbal.render(info);
      // Where the nose points: the airplane's +X axis, turned.
      rotateVec3(nosePoint, gimbal.orientation, [1, 0, 0]);
      nose.textContent = t(
        {
          pt: 'O nariz aponta para ({x}; {y}; {z})',
          en: 'The nose points along ({x}, {y}, {z})',
        },
        {
          x: formatNumber(nosePoint[0] as number, 3),
          y: formatNumber(nosePoint[1] as number, 3),
          z: formatNumber(nosePoint[2] as number, 3),
        },
      );
    },
  };
});
