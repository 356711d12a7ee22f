// A render with the method set (the settings otherwise as given).
#pragma once

#include "render/renderer.h"

namespace vsl::test {

inline RenderResult render_as(Context& ctx, const Scene& scene, RenderSettings s, Method m) {
  s.method = m;
  return render(ctx, scene, s);
}

}  // namespace vsl::test
