#include "host/virtual_light.h"

namespace vsl {

const char* light_kind_name(LightKind kind) {
  switch (kind) {
    case LightKind::Surface: return "surface";
    case LightKind::AreaSample: return "area";
    case LightKind::Point: return "point";
    case LightKind::Spot: return "spot";
    case LightKind::Directional: return "directional";
    case LightKind::EnvironmentSample: return "environment";
  }
  return "?";
}

}  // namespace vsl
