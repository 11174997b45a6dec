/**
 * The lesson's rotation math, the public entry for programs outside the project.
 *
 * Conventions (see CURRICULUM.md): quaternions are gl-matrix `quat`s [x, y, z, w] = [q1, q2, q3, q0]
 * (the lecture writes q0 first); matrices are column-major `mat3`s acting on column vectors; angles
 * in radians; Euler conventions as in scipy.spatial.transform.Rotation. Every function writes into
 * its first argument `out` (which may alias an input) and returns it, without allocating. Use
 * Float64Array or plain arrays for precision: gl-matrix's own `create()` gives Float32Array.
 * The one exception is `symbolic.ts`, which builds formulas for display and allocates freely.
 */
export * from './angle';
export * from './quat';
export * from './euler';
export * from './interpolate';
export * from './matrix';
export * from './complex';
export * from './sphere';
export * from './hypersphere';
export * from './arcball';
export * from './random';
export * from './symbolic';
export * from './gimbal';
export * from './quat-algebra';
export * from './sequence';
