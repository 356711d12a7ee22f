#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_ARB_shader_viewport_layer_array : require
#include "shared/shadow.h"

// shadow.vert for cut-out materials: also hands the fragment shader what
// the base colour's alpha needs.
layout(location = 0) in vec3 in_position;
layout(location = 2) in vec2 in_uv;
layout(location = 4) in vec2 in_uv1;
layout(location = 5) in vec4 in_color;

layout(push_constant) uniform Push { ShadowPush pc; };
layout(std430, binding = SHADOW_BIND_LIGHTS) readonly buffer Lights { GpuLight lights[]; };
layout(std430, binding = SHADOW_BIND_VIEWS) readonly buffer Views { GpuShadowView views[]; };

layout(location = 0) out vec2 v_uv;
layout(location = 1) out vec2 v_uv1;
layout(location = 2) out float v_alpha;

void main() {
  GpuShadowView view = views[pc.first_view + gl_InstanceIndex];
  GpuLight light = lights[view.light];
  if (int(light.position.w) == LIGHT_DIRECTIONAL) {
    gl_Position = ortho_clip(in_position - light.position.xyz, light.axis.xyz, light.shadow.z);
  } else {
    gl_Position = cube_face_clip(shadow_local(light, in_position - light.position.xyz), int(view.face),
                                 light.shadow.y);
  }
  gl_Layer = int(view.layer);
  v_uv = in_uv;
  v_uv1 = in_uv1;
  v_alpha = in_color.a;
}
