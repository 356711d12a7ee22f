// Host/device structs and binding numbers for the raster passes. std430
// layout: only vec4 and scalar members in a 16-byte rhythm, checked on the
// host with static_assert (see render/layout_checks.cpp).
#ifndef VSL_SHARED_TYPES_H
#define VSL_SHARED_TYPES_H

#include "shared/lang.h"

VSL_BEGIN

// One texture slot of a material (scene TextureRef): uv' = (dot(u.xyz,
// (uv, 1)), dot(v.xyz, (uv, 1))) from TEXCOORD_(u.w); present if v.w > 0.5.
struct GpuTextureRef {
  vec4 u;
  vec4 v;
};

// A material as the G-buffer pass reads it (scene Material, flattened).
struct GpuMaterial {
  vec4 base_color;      // linear RGBA factor
  vec4 emission;        // rgb radiance, w: 1 if double-sided
  vec4 params;          // metallic, roughness, anisotropy strength, anisotropy rotation
  vec4 specular;        // rgb specular colour factor, w: specular factor
  vec4 extra;           // x: ior, y: alpha cutoff (< 0: opaque), z: normal scale, w: unused
  GpuTextureRef base_tex;      // sRGB
  GpuTextureRef mr_tex;        // linear: B metallic, G roughness
  GpuTextureRef normal_tex;    // linear
  GpuTextureRef emissive_tex;  // sRGB
};

// A light that is shadow-mapped: punctual lights and point samples on area
// emitters (cosine emission).
#define LIGHT_POINT 0
#define LIGHT_SPOT 1
#define LIGHT_AREA_SAMPLE 2
#define LIGHT_DIRECTIONAL 3
// A light emitting into the hemisphere about axis.xyz: a cube oriented by
// that axis, without its back face (5 views).
#define LIGHT_HEMI 4
struct GpuLight {
  vec4 position;   // xyz, w: kind (LIGHT_*)
  vec4 axis;       // xyz: area normal / spot or directional travel direction; w: spot cos(outer)
  vec4 intensity;  // rgb: I (point/spot, W/sr), Le*A/pdf (area sample), E (directional); w: spot cos(inner)
  vec4 shadow;     // x: first layer, y: near, z: farthest scene point (or ortho half-extent), w: unused
};

// One rendered shadow view: which light, which cube face, which layer.
struct GpuShadowView {
  uint light;  // index into the light buffer
  uint face;   // 0..5 cube faces (+x,-x,+y,-y,+z,-z); 0 for directional
  uint layer;  // array layer of the shadow image
  uint pad;
};

struct GbufferPush {
  mat4 view_proj;
  uint material;
  uint pad0, pad1, pad2;
};

struct ShadowPush {
  uint first_view;
  uint resolution;
  uint material;  // cut-out draws: the material whose alpha cuts holes
  uint pad0;
};

struct ShadePush {
  vec4 camera;       // xyz camera position, w: weight of this pass (1/spp)
  vec4 light_frame;  // columns: where the lights' maps sit (shared/light_shadow.h)
  uint first_light;  // into the light buffer
  uint light_count;
  uint add_emission;  // 1 on the first batch
  uint width;
  uint height;
  uint shadow_resolution;
  float normal_offset;  // shadow normal offset, in shadow-map texels
  uint seed;            // sample sequences of the VSL estimator
  float clamp_max;      // vpl-clamped: largest RGB channel per light
  float vsl_multiplier; // times vsl_sample_count
  uint origin_x, origin_y;  // compute: the first pixel of the dispatch (--crop)
  uint tiles_x;             // tiles per row of the whole image (TILE_SIZE)
  uint area_w, area_h;      // the --crop window's size
  uint light_cull;         // tile_cull.comp: 0 sets every bit (culling off)
};

// MRCS rows: one row per sampled pixel.
struct RowPush {
  vec4 camera;        // xyz camera position
  vec4 scene;         // xyz bounding-sphere centre, w radius
  uint row_count;     // rows in the whole matrix
  uint first_row;     // first row of this batch
  uint batch_rows;    // rows per shadow batch
  uint light_count;   // N, columns of the matrix
  uint shadow_resolution;
  float normal_offset;
  uint seed;
  float clamp_max;
  float vsl_multiplier;
  uint pad0, pad1, pad2;
};

VSL_END

#define GBUF_POSITION 0
#define GBUF_NORMAL 1
#define GBUF_BASE 2
#define GBUF_EMISSION 3
#define GBUF_GEOMETRIC 4
#define GBUF_TANGENT 5
#define GBUF_COUNT 6

// Shading pass bindings (set 0).
#define SHADE_BIND_GBUFFER 0  // GBUF_COUNT storage images, bindings 0..5
#define SHADE_BIND_ACCUM 6
#define SHADE_BIND_LIGHTS 7
#define SHADE_BIND_SHADOW 8
#define SHADE_BIND_MATERIALS 9
// Many-light passes: VslLight records at SHADE_BIND_LIGHTS, their shadow
// maps' GpuLight entries here. For columns, GpuLight.intensity carries x: the
// MRCS weight, y: the light's index in the full set (its sample stream).
#define SHADE_BIND_SHADOW_INFO 10
// Rows: the sampled pixels (uvec2), and the reduced matrix (vec4 per entry).
#define ROWS_BIND_PIXELS 11
#define ROWS_BIND_MATRIX 12
#define ROWS_BIND_ROW_LIGHTS 13
// Columns: each light's PackedLightEval (shared/light.h).
#define SHADE_BIND_LIGHT_EVALS 14
// Columns: per screen tile, a bit per batch light that the tile may
// receive (shared/tile_cull.h), and the tiles' receiver bounds.
#define SHADE_BIND_TILE_MASKS 15
#define SHADE_BIND_TILE_BOUNDS 16
#define SHADE_BIND_TILE_COUNTS 17  // per tile: (tile, light) pairs kept, and with receivers
#define TILE_SIZE 8  // pixels per tile side: CONFIG_PIXEL_GROUP's workgroup

// Methods (specialization constant METHOD): shared/method.h.
#include "shared/method.h"

// G-buffer pass bindings.
#define GBUF_SET_SCENE 0
#define GBUF_BIND_MATERIALS 0
#define GBUF_SET_MATERIAL 1
#define GBUF_BIND_BASE_TEXTURE 0
#define GBUF_BIND_MR_TEXTURE 1
#define GBUF_BIND_NORMAL_TEXTURE 2
#define GBUF_BIND_EMISSIVE_TEXTURE 3
#define GBUF_TEXTURE_COUNT 4

// Shadow pass bindings.
#define SHADOW_BIND_LIGHTS 0
#define SHADOW_BIND_VIEWS 1
#define SHADOW_BIND_MATERIALS 2

#endif
