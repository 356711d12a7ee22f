#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/types.h"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in vec4 in_tangent;
layout(location = 4) in vec2 in_uv1;
layout(location = 5) in vec4 in_color;

layout(push_constant) uniform Push { GbufferPush pc; };

layout(location = 0) out vec3 v_position;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec2 v_uv;
layout(location = 3) out vec4 v_tangent;
layout(location = 4) out vec2 v_uv1;
layout(location = 5) out vec4 v_color;

void main() {
  v_position = in_position;
  v_normal = in_normal;
  v_uv = in_uv;
  v_tangent = in_tangent;
  v_uv1 = in_uv1;
  v_color = in_color;
  gl_Position = pc.view_proj * vec4(in_position, 1.0);
}
