/** The lesson's meshes. */
export * from './mesh';
export { createCube } from './cube';
export { createAirplane } from './airplane';
export { createLetterF, LETTER_F_BOXES } from './letter-f';
export {
  createArrow,
  createAxes,
  createAxisLines,
  createGreatCircle,
  createSphere,
  createTorus,
} from './shapes';
