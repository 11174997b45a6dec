#version 300 es
// The flat layer of the complex-plane widget (src/gl/plane-painter.ts): points of the plane, in plane
// units, placed on the canvas by one scale and offset.
precision highp float;

uniform vec4 u_view;  // plane units to clip space: clip = a_position * u_view.xy + u_view.zw

in vec2 a_position;
in vec3 a_local;      // xy: device pixels from the stroke's middle or the disc's centre; z: half width
in vec4 a_color;

out vec3 v_local;
out vec4 v_color;

void main() {
  v_local = a_local;
  v_color = a_color;
  gl_Position = vec4(a_position * u_view.xy + u_view.zw, 0.0, 1.0);
}
