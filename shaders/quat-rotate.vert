#version 300 es
// Rotates each vertex by the quaternion u_rotation, then places and projects it.
precision highp float;

#include "quat.glsl"

uniform vec4 u_rotation;      // unit quaternion (x, y, z, w), scalar in w
uniform vec3 u_translation;   // where the rotated model goes, in world space
uniform float u_scale;        // uniform scale, applied before the rotation
uniform mat4 u_viewProjection;

in vec3 a_position;
in vec3 a_normal;
in vec3 a_color;

out vec3 v_normal;
out vec3 v_color;

void main() {
  vec3 world = quatRotate(u_rotation, a_position * u_scale) + u_translation;
  v_normal = quatRotate(u_rotation, a_normal);
  v_color = a_color;
  gl_Position = u_viewProjection * vec4(world, 1.0);
}
