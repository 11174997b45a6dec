// The worker's side: the GL work, then its timings back to the page after the frame.
import { glWork } from './gl-work.js';

self.onmessage = (event) => {
  const { canvas, width, height } = event.data;
  const times = glWork(canvas, width, height);
  requestAnimationFrame(() => self.postMessage(times));
};
