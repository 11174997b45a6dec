/** The lesson's meshes. */
export * from './mesh';
export { createCube } from './cube';
export { createAirplane } from './airplane';
export { createArrow, createAxes, createGreatCircle, createSphere, createTorus } from './shapes';
export { createGimbalRing, createGimbalStand, createTraceCircle } from './gimbal';
