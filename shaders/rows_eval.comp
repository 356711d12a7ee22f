#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/config.h"
#include "shared/types.h"
#include "gbuffer_read.glsl"
#include "many_light.glsl"
#include "shadow_lookup.glsl"

// MRCS rows, step 2: every light evaluated at each row's point, with the
// visibility of the light's centre in that row's cube map. Writes this
// batch's rows of the reduced matrix, row-major (batch row i, light j at
// i * N + j): the matrix is read back batch by batch, so it never needs
// more than one storage buffer's range.
layout(local_size_x = CONFIG_ITEM_GROUP) in;

layout(std430, binding = SHADE_BIND_LIGHTS) readonly buffer Lights { VslLight lights[]; };
layout(binding = SHADE_BIND_SHADOW) uniform sampler2DArrayShadow shadow_maps;
layout(std430, binding = ROWS_BIND_PIXELS) readonly buffer Pixels { uvec2 pixels[]; };
layout(std430, binding = ROWS_BIND_MATRIX) writeonly buffer Matrix { vec4 matrix[]; };
layout(std430, binding = ROWS_BIND_ROW_LIGHTS) readonly buffer RowLights { GpuLight row_lights[]; };

layout(push_constant) uniform Push { RowPush pc; };

void main() {
  uint j = gl_GlobalInvocationID.x;
  uint i = pc.first_row + gl_GlobalInvocationID.y;
  if (j >= pc.light_count || i >= pc.row_count || gl_GlobalInvocationID.y >= pc.batch_rows) return;
  uvec2 px = pixels[i];
  vec3 value = vec3(0.0);
  Receiver r;
  vec3 ng;
  GpuLight row = row_lights[i];
  if (read_receiver(ivec2(px), pc.camera.xyz, r, ng) && row.intensity.x > 0.5) {
    VslLight L = lights[j];
    uint pixel = px.y * uint(imageSize(g_position).x) + px.x;
    vec3 c = light_contribution(r, L, light_stream(pixel, j, pc.seed), pc.clamp_max, pc.vsl_multiplier);
    // Visibility as the columns test it (shade_many.comp), from the row's
    // cube map: the light's centre, or for a directional light a point
    // upstream outside the scene. The row point is the map's centre, so the
    // receiver-side test is that the light lies in front of its surface;
    // a light on a surface is offset only along its own normal.
    vec3 q = L.p_radius.xyz;
    vec3 n_off;
    int kind = light_kind(L);
    if (kind == VL_DIRECTIONAL) {
      q = row.position.xyz - L.n_kind.xyz * (2.0 * pc.scene.w);
      n_off = -L.n_kind.xyz;
    } else if (kind == VL_SURFACE || kind == VL_AREA) {
      n_off = L.n_kind.xyz;
      q += n_off * (CONFIG_LIGHT_LIFT * pc.scene.w);
    } else {
      n_off = normalize(row.position.xyz - q);
    }
    if ((c.x > 0.0 || c.y > 0.0 || c.z > 0.0) && dot(ng, q - row.position.xyz) > 0.0)
      value = c * shadow_visibility(shadow_maps, row, q, n_off, float(pc.shadow_resolution), pc.normal_offset);
  }
  matrix[gl_GlobalInvocationID.y * pc.light_count + j] = vec4(value, 0.0);
}
