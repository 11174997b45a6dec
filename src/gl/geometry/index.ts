/** The lesson's meshes. */
export * from './mesh';
export { createCube } from './cube';
export { createAirplane } from './airplane';
export {
  createArrow,
  createAxes,
  createAxisLines,
  createGreatCircle,
  createSphere,
  createTorus,
} from './shapes';
