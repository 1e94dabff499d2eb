#version 450
// A full-screen quad for ps1x's pixel shaders: four vertices drawn as a triangle strip, each
// with a clip-space position and one value for every input location a ps.1.x shader can read
// (v0 and v1 at locations 0 and 1, t0..t5 at 2..7; Reflection::inputs says which it reads).
// The values are interpolated linearly across the quad, as the reference interpolates them.
layout(location = 0) in vec2 position;
layout(location = 1) in vec4 in0;
layout(location = 2) in vec4 in1;
layout(location = 3) in vec4 in2;
layout(location = 4) in vec4 in3;
layout(location = 5) in vec4 in4;
layout(location = 6) in vec4 in5;
layout(location = 7) in vec4 in6;
layout(location = 8) in vec4 in7;

layout(location = 0) out vec4 out0;
layout(location = 1) out vec4 out1;
layout(location = 2) out vec4 out2;
layout(location = 3) out vec4 out3;
layout(location = 4) out vec4 out4;
layout(location = 5) out vec4 out5;
layout(location = 6) out vec4 out6;
layout(location = 7) out vec4 out7;

void main() {
  gl_Position = vec4(position, 0.0, 1.0);
  out0 = in0;
  out1 = in1;
  out2 = in2;
  out3 = in3;
  out4 = in4;
  out5 = in5;
  out6 = in6;
  out7 = in7;
}
