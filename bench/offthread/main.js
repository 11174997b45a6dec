// The GL work on the page's main thread, as the site does it now.
import { afterFirstPaint, demoCanvas, glWork, report } from './gl-work.js';

const { canvas, width, height } = demoCanvas();
await afterFirstPaint();
const times = glWork(canvas, width, height);
requestAnimationFrame(() => report(times));
