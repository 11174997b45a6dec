// Rotation by a unit quaternion, shared by every shader of the lesson.
// q = (x, y, z, w): the vector part in xyz, the scalar in w (gl-matrix's order; the lecture writes
// the scalar first, q = q0 + i q1 + j q2 + k q3, so q0 = w).
// This chunk has no #version line: it is pasted into the shaders that use it, GLSL ES 1.00 or 3.00.

// v' = q v q^-1, in the two-cross-product form that `rotateVec3` in src/math/quat.ts also uses:
//   t = 2 (u x v),  v' = v + w t + u x t,  with u = q.xyz.
// Assumes |q| = 1.
vec3 quatRotate(vec4 q, vec3 v) {
  vec3 t = 2.0 * cross(q.xyz, v);
  return v + q.w * t + cross(q.xyz, t);
}
