#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared/types.h"
#include "columns.glsl"

// Column shading as a full-screen pass (the seed's GPU form): each batch of
// column lights is one draw whose fragments add their light into the
// RGBA32F attachment by additive blending.
layout(location = 0) out vec4 out_add;

void main() { out_add = shade_columns(ivec2(gl_FragCoord.xy)); }
