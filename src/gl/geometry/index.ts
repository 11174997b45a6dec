/** The lesson's meshes. */
export * from './mesh';
export { createCube } from './cube';
export { createAirplane } from './airplane';
export { OBJ_MAX_BYTES, OBJ_MAX_TRIANGLES, parseObj, type ObjProblem, type ObjResult } from './obj';
export {
  createArrow,
  createAxes,
  createAxisLines,
  createGreatCircle,
  createSphere,
  createTorus,
} from './shapes';
