#version 300 es
// Flat colour with a soft key light and a little ambient, so shapes read as 3D.
precision mediump float;

uniform vec3 u_lightDirection;  // unit vector toward the light, world space
uniform float u_ambient;        // 0..1, light that reaches faces turned away

in vec3 v_normal;
in vec3 v_color;

out vec4 outColor;

void main() {
  float diffuse = max(dot(normalize(v_normal), u_lightDirection), 0.0);
  outColor = vec4(v_color * (u_ambient + (1.0 - u_ambient) * diffuse), 1.0);
}
