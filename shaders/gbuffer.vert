#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/types.h"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in vec4 in_tangent;

layout(push_constant) uniform Push { GbufferPush pc; };

layout(location = 0) out vec3 v_position;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec2 v_uv;
layout(location = 3) out vec4 v_tangent;

void main() {
  v_position = in_position;
  v_normal = in_normal;
  v_uv = in_uv;
  v_tangent = in_tangent;
  gl_Position = pc.view_proj * vec4(in_position, 1.0);
}
