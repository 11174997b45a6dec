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
import { bindUrlState } from '../../ui/demo/demo-state';
import { h } from '../../ui/shell/dom';
import { formatNumber } from '../../ui/format/format';
import { GimbalDemo, gimbalFields } from '../../ui/scene/gimbal-demo';
import { mountSlide } from '../../ui/shell/shell';
import { t } from '../../ui/shell/strings';
import { defineState } from '../../ui/demo/url-state';

const STATE = defineState(
  gimbalFields({ seq: 'ZYX', alpha: degToRad(30), beta: degToRad(-20), gamma: degToRad(15) }),
);

mountSlide((context) => {
  const url = bindUrlState(STATE, context);
  const nose = h('p', { className: 'readout-line' });
  const nosePoint = new Float64Array(3);
  const demo = new GimbalDemo(context, url.values, () => url.save(), {
    label: {
      pt: 'Um avião preso a três anéis encaixados um no outro (um cardã), cada anel na cor do eixo em torno do qual gira: X vermelho, Y verde, Z azul.',
      en: 'An airplane held by three rings nested one in another (a gimbal), each ring in the colour of the axis it turns about: X red, Y green, Z blue.',
    },
    motionNames: true,
    onChange: ({ orientation }) => {
      // Where the nose points: the airplane's +X axis, turned.
      rotateVec3(nosePoint, orientation, [1, 0, 0]);
      nose.textContent = t(
        { pt: 'O nariz aponta para ({x}; {y}; {z})', en: 'The nose points along ({x}, {y}, {z})' },
        {
          x: formatNumber(nosePoint[0] as number, 3),
          y: formatNumber(nosePoint[1] as number, 3),
          z: formatNumber(nosePoint[2] as number, 3),
        },
      );
    },
  });
  demo.orientationReadout.append(nose);
  context.controls.append(demo.sequenceControl, demo.ringControls, demo.buttons);
  context.readouts.append(demo.orientationReadout, demo.lockReadout);
  return { dispose: () => demo.dispose() };
});
