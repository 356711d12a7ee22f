#include "view/frame_source.h"

#include <chrono>
#include <cmath>
#include <filesystem>

#include "render/renderer.h"

namespace vsl {

FrameSource::FrameSource(Context& ctx, std::function<Scene()> load) : ctx_(ctx), load_(std::move(load)) { reload(); }

void FrameSource::reload() {
  Scene s = load_();
  renderer_.reset();
  scene_ = std::move(s);
  renderer_ = std::make_unique<Renderer>(&ctx_, scene_);
}

void FrameSource::set_camera(const Camera& c) {
  if (scene_.cameras.empty()) scene_.cameras.push_back(c);
  else scene_.cameras[0] = c;
}

Image FrameSource::render(const RenderSettings& s, RenderStats& stats) {
  RenderSettings frame = s;
  if (s.method == Method::Pt) {
    frame.spp = 1;  // one pass per frame: the mean over frames is the refinement
    frame.time_limit = 0.0, frame.checkpoint = 0;
  }
  RenderResult r = renderer_->render(frame);
  stats = std::move(r.stats);
  return std::move(r.image);
}

std::vector<std::uint8_t> to_display(const Image& img, float exposure) {
  std::vector<std::uint8_t> out(std::size_t(img.width) * img.height * 4);
  const float scale = std::exp2(exposure);
  for (std::size_t i = 0; i < out.size() / 4; ++i) {
    for (int c = 0; c < 3; ++c) out[4 * i + c] = to_srgb8(img.rgba[4 * i + c] * scale);
    out[4 * i + 3] = 255;
  }
  return out;
}

std::string write_screenshot(const std::string& path, const Image& img, float exposure) {
  std::filesystem::path exr(path), png(path);
  exr.replace_extension(".exr");
  png.replace_extension(".png");
  write_exr(exr.string(), img, {{"vsl:source", "vsl view"}});
  write_png(png.string(), img, exposure);
  return exr.string() + " and " + png.string();
}

}  // namespace vsl
