#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_ARB_shader_viewport_layer_array : require
#include "shared/shadow.h"

// One instance per shadow view: the vertex shader picks the light, the cube
// face and the array layer, so a whole batch of maps is one draw.
layout(location = 0) in vec3 in_position;

layout(push_constant) uniform Push { ShadowPush pc; };
layout(std430, binding = SHADOW_BIND_LIGHTS) readonly buffer Lights { GpuLight lights[]; };
layout(std430, binding = SHADOW_BIND_VIEWS) readonly buffer Views { GpuShadowView views[]; };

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
}
