#version 300 es
// Smooth edges without multisampling: the last device pixel of a stroke or disc fades out, by its
// distance from the middle (v_local.xy) against the half width or radius (v_local.z).
precision highp float;

in vec3 v_local;
in vec4 v_color;

out vec4 outColor;

void main() {
  float coverage = clamp(v_local.z + 0.5 - length(v_local.xy), 0.0, 1.0);
  float alpha = v_color.a * coverage;
  outColor = vec4(v_color.rgb * alpha, alpha);  // premultiplied: blend with (ONE, ONE_MINUS_SRC_ALPHA)
}
