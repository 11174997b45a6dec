/** The lesson's meshes. */
export * from './mesh';
export { createCube } from './cube';
export { createAirplane } from './airplane';
export * from './shapes';
export * from './trace';
export * from './gimbal';
export { OBJ_MAX_BYTES, OBJ_MAX_TRIANGLES } from './obj-limits';
// The reader itself (./obj) is imported where a file arrives, so pages load it only then.
export type { ObjProblem, ObjResult } from './obj';
export { createLetterF, LETTER_F_BOXES } from './letter-f';
