// vsl merge: joins the parts of one render (issue 16), --crop tiles and
// --passes ranges, into the image one machine makes.
//
// A part is a vsl EXR: its data window is its tile in the display window;
// vsl:settings (every setting but the crop and the pass range) and
// vsl:scene must match across parts; a progressive part (pt,
// vsl-progressive) carries vsl:passFirst and vsl:passes, the passes it
// rendered. The tiles must cover the image exactly once; a tile's pass
// ranges must not overlap, and every tile must have the same ones. Each
// pixel is the mean of its ranges weighted by their passes (one part: its
// values unchanged, so tiles join bit for bit).
#pragma once

#include <string>
#include <vector>

#include "core/image.h"

namespace vsl {

struct ImagePart {
  std::string path;
  Image image;
  Metadata meta;
  ImageWindow window;  // full size filled in
};

ImagePart read_part(const std::string& path);

struct MergedImage {
  Image image;
  Metadata meta;  // the parts' scene and settings, the passes in all
  int tiles = 0, pass_ranges = 0;
};

// Throws vsl::Error, one line naming the part, for anything that does not
// join into one image.
MergedImage merge_parts(const std::vector<ImagePart>& parts);

}  // namespace vsl
