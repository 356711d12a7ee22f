// False-colour pictures of how an image departs from a reference.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/image.h"

namespace vsl {

// A diverging map for t in [-1, 1]: blue at -1, white at 0, red at +1
// (clamped outside; non-finite t is black). The end colours are the
// cool-warm map's (Moreland 2009), so that equal |t| reads as equally strong.
std::array<std::uint8_t, 3> diverging_colour(float t);

// Per pixel, (lum(x) - lum(r)) / sqrt(lum(r)^2 + 0.01) on Rec. 709 luminance:
// the signed root of the relMSE's per-pixel term, on luminance. NaN where the
// image's pixel is not finite.
std::vector<float> relative_luminance_difference(const Image& img, const Image& ref);

// The difference above as 8-bit RGB, +-range at full colour: red where the
// image is brighter than the reference, blue where it is darker.
std::vector<std::uint8_t> difference_picture(const Image& img, const Image& ref, float range);

}  // namespace vsl
