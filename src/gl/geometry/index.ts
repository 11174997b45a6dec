/** The lesson's meshes. */
export * from './mesh';
export { createCube } from './cube';
export { createAirplane } from './airplane';
export * from './shapes';
export * from './trace';
export * from './gimbal';
export { OBJ_MAX_BYTES, OBJ_MAX_TRIANGLES, parseObj, type ObjProblem, type ObjResult } from './obj';
export { createLetterF, LETTER_F_BOXES } from './letter-f';
