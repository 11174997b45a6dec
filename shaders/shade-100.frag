// GLSL ES 1.00 twin of shade.frag, for WebGL1. Keep the two in step (a unit test compares them).
precision mediump float;

uniform vec3 u_lightDirection;  // unit vector toward the light, world space
uniform float u_ambient;        // 0..1, light that reaches faces turned away

varying vec3 v_normal;
varying vec3 v_color;

void main() {
  float diffuse = max(dot(normalize(v_normal), u_lightDirection), 0.0);
  gl_FragColor = vec4(v_color * (u_ambient + (1.0 - u_ambient) * diffuse), 1.0);
}
