/**
 * The playground: the arcball of slide 23 at full size, on a page of its own, with the slide shell
 * around it (language and units switches, URL state, copy link, present mode). Its figure fills
 * the screen, so a refused file is also said over the figure (refusal-over-figure.ts).
 */
import { createArcballDemo } from '../slides/arcball/demo';
import { mountSlide } from '../ui/shell';
import { showRefusalsOverFigure } from './refusal-over-figure';

mountSlide((context) => {
  const demo = createArcballDemo(context, { page: 'playground' });
  const refusals = showRefusalsOverFigure(context.stage);
  return {
    dispose() {
      refusals.dispose();
      demo.dispose();
    },
  };
});
