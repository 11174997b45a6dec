/**
 * The smallest slide on the demo runtime, built in test builds only (README, "Adding a slide"): one
 * angle θ about z, an airplane turned by it and its quaternion. Its wiring is the `mountDemo` call.
 */
import 'katex/dist/katex.min.css';
import { quatFromAxisAngle } from '../../../../src/math/quat';
import { degToRad } from '../../../../src/math/angle';
import { mountDemo } from '../../../../src/ui/demo/runtime';
import { angle, defineState } from '../../../../src/ui/demo/url-state';
import { createModelStage } from '../../../../src/ui/scene/model-stage';
import { angleSliderFor } from '../../../../src/ui/widgets/angle-slider';
import { QuaternionReadout } from '../../../../src/ui/widgets/readouts';

const STATE = defineState({ theta: angle({ default: degToRad(30), min: -Math.PI, max: Math.PI }) });

mountDemo(STATE, (demo) => {
  const q = new Float64Array(4);
  const { stage, controls, readouts } = demo.context;
  const models = demo.own(
    createModelStage(
      stage,
      { pt: 'Um avião girado em torno de z.', en: 'An airplane turned about z.' },
      [{ mesh: 'airplane', rotation: () => q, label: () => 'q' }],
    ),
  );
  const theta = angleSliderFor(demo, 'theta', {
    label: { pt: 'Ângulo θ', en: 'Angle θ' },
    axis: 'z',
  });
  const readout = demo.own(new QuaternionReadout());
  controls.append(theta.element);
  readouts.append(readout.element);
  return {
    render({ settled }) {
      readout.set(quatFromAxisAngle(q, [0, 0, 1], demo.values.theta));
      models.refresh();
      if (settled) demo.context.announce(readout.summary());
    },
  };
});
