/**
 * The playground: the arcball of slide 23 at full size, on a page of its own, with the slide shell
 * around it (language and units switches, URL state, copy link, present mode).
 */
import { createArcballDemo } from '../slides/arcball/demo';
import { mountSlide } from '../ui/shell';

mountSlide((context) => createArcballDemo(context, { page: 'playground' }));
