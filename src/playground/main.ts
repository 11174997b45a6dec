/**
 * The playground: the arcball slide's demo at full size, on a page of its own, with the slide shell
 * around it (language and units switches, URL state, copy link, present mode). Its figure fills
 * the screen, so a refused file is also said over the figure (refusal-over-figure.ts, loaded
 * beside the page: it is needed at the first dropped file, not for the first frame).
 */
import { createArcballDemo } from '../slides/arcball/demo';
import { mountSlide } from '../ui/shell/shell';

mountSlide((context) => {
  const demo = createArcballDemo(context, { page: 'playground' });
  let disposed = false;
  let refusals: { dispose(): void } | null = null;
  void import('./refusal-over-figure').then(
    ({ showRefusalsOverFigure }) => {
      if (!disposed) refusals = showRefusalsOverFigure(context.stage);
    },
    // Not loaded (offline before any visit): the status line under the figure still says it.
    () => {},
  );
  return {
    dispose() {
      disposed = true;
      refusals?.dispose();
      demo.dispose();
    },
  };
});
