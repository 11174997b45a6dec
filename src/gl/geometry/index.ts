/** The lesson's meshes. */
export * from './mesh';
export { createCube } from './cube';
export { createAirplane } from './airplane';
export * from './shapes';
export * from './trace';
export * from './gimbal';
