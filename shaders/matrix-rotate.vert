#version 300 es
// The same transform as quat-rotate.vert, with the rotation as a 4x4 model matrix: what most
// engines do. The lesson draws through the quaternion shader; this one is its reference in the
// render-parity test and the benchmark, and shows the matrix route on the quaternion-to-matrix slide.
precision highp float;

uniform mat4 u_model;         // rotation (and scale, translation) as a matrix
uniform mat3 u_normalMatrix;  // inverse transpose of u_model's 3x3: normals stay normal under shear
uniform mat4 u_viewProjection;

in vec3 a_position;
in vec3 a_normal;
in vec3 a_color;

out vec3 v_normal;
out vec3 v_color;

void main() {
  v_normal = u_normalMatrix * a_normal;
  v_color = a_color;
  gl_Position = u_viewProjection * u_model * vec4(a_position, 1.0);
}
