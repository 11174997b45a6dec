/**
 * "Quatérnios como rotações?": Shoemake's arcball, a sphere around the object that the
 * reader drags to turn it (the demo itself is in demo.ts, shared with the playground page).
 */
import 'katex/dist/katex.min.css';
import { mountDemo } from '../../ui/demo/runtime';
import { setupArcball, STATE } from './demo';

mountDemo(STATE, (demo) => setupArcball(demo, { page: 'slide' }));
