/**
 * The playground: the arcball slide's demo at full size, on a page of its own, with the slide shell
 * around it (language and units switches, URL state, copy link, present mode). Its figure fills
 * the screen, so a refused file is also said over the figure (refusal-over-figure.ts, loaded
 * beside the page: it is needed at the first dropped file, not for the first frame).
 */
import { setupArcball, STATE } from '../slides/arcball/demo';
import { mountDemo } from '../ui/demo/runtime';

mountDemo(STATE, (demo) => {
  const view = setupArcball(demo, { page: 'playground' });
  // Not loaded (offline before any visit): the status line under the figure still says it.
  demo.load(import('./refusal-over-figure'), ({ showRefusalsOverFigure }) =>
    showRefusalsOverFigure(demo.context.stage),
  );
  return view;
});
