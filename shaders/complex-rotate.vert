#version 300 es
// Turns a flat shape by a complex number. The vertex (x, y) is the complex number x + yi, and
// multiplying it by u_rotor = a + bi gives
//   (a + bi)(x + yi) = (x·a − y·b) + (x·b + y·a)i.
// With |u_rotor| = 1 that is a rotation by arg u_rotor about the origin; any other length also
// scales the shape by |u_rotor|.
precision highp float;

uniform vec2 u_rotor;    // the complex number a + bi, as (a, b)
uniform vec4 u_view;     // plane units to clip space: clip = z * u_view.xy + u_view.zw
uniform float u_opacity; // 1 for the shape, less for the faded copies behind it

in vec3 a_position;      // the shape's vertex in the plane (z is 0)
in vec3 a_color;

out vec3 v_local;
out vec4 v_color;

vec2 complexMultiply(vec2 z, vec2 w) {
  return vec2(z.x * w.x - z.y * w.y, z.x * w.y + z.y * w.x);
}

void main() {
  vec2 turned = complexMultiply(a_position.xy, u_rotor);
  v_local = vec3(0.0, 0.0, 1.0e4);  // plane.frag: a fill, fully covered
  v_color = vec4(a_color, u_opacity);
  gl_Position = vec4(turned * u_view.xy + u_view.zw, 0.0, 1.0);
}
