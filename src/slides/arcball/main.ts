/**
 * "Quatérnios como rotações?": Shoemake's arcball, a sphere around the object that the
 * reader drags to turn it (the demo itself is in demo.ts, shared with the playground page).
 */
import 'katex/dist/katex.min.css';
import { mountDemo } from '../../ui/demo/runtime';
import { arcballDemo } from './demo';

mountDemo(arcballDemo({ page: 'slide' }));
