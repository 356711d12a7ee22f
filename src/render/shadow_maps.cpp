#include "render/shadow_maps.h"

#include "gpu/context.h"

namespace vsl {

void ShadowMapReturn::operator()(Image2D* image) const {
  std::unique_ptr<Image2D> owned(image);
  if (std::shared_ptr<ShadowMapPool> p = pool.lock()) p->free = std::move(owned);  // frees the one it held, if any
}

ShadowMaps acquire_shadow_maps(Context& ctx, uint32_t resolution, uint32_t layers) {
  auto pool = std::static_pointer_cast<ShadowMapPool>(
      ctx.cached("shadow map pool", [] { return std::make_shared<ShadowMapPool>(); }));
  std::unique_ptr<Image2D> image = std::move(pool->free);
  // A larger image serves too (the pass clears and draws only its layers),
  // but not one that holds more than twice the memory asked for.
  if (image && !(image->desc().width == resolution && image->desc().layers >= layers &&
                 image->desc().layers <= 2 * layers))
    image.reset();  // freed before the new one is made
  if (!image) {
    ImageDesc d;
    d.format = VK_FORMAT_D32_SFLOAT;
    d.width = d.height = resolution;
    d.layers = layers;
    d.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    d.view_type = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
    image = std::make_unique<Image2D>(ctx, d);
  }
  return ShadowMaps(image.release(), ShadowMapReturn{pool});
}

}  // namespace vsl
