// GLSL ES 1.00 twin of quat-rotate.vert, for WebGL1. Keep the two in step (a unit test compares them).
precision highp float;

#include "quat.glsl"

uniform vec4 u_rotation;      // unit quaternion (x, y, z, w), scalar in w
uniform vec3 u_translation;   // where the rotated model goes, in world space
uniform float u_scale;        // uniform scale, applied before the rotation
uniform mat4 u_viewProjection;

attribute vec3 a_position;
attribute vec3 a_normal;
attribute vec3 a_color;

varying vec3 v_normal;
varying vec3 v_color;

void main() {
  vec3 world = quatRotate(u_rotation, a_position * u_scale) + u_translation;
  v_normal = quatRotate(u_rotation, a_normal);
  v_color = a_color;
  gl_Position = u_viewProjection * vec4(world, 1.0);
}
