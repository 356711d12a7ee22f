// Materials: metallic-roughness factors, the extensions vsl models, and base
// colour textures decoded to RGBA8. Factor ranges follow the glTF schemas.
#include <cfloat>
#include <cmath>
#include <cstring>
#include <map>
#include <tuple>

#include "scene/gltf_internal.h"

namespace vsl::gltf {
namespace {

struct MatCtx {
  const Ctx& ctx;
  std::string obj;  // "material 3"

  float number(const std::string& what, double v, double lo, double hi) const {
    if (!std::isfinite(v) || v < lo || v > hi || std::fabs(v) > double(FLT_MAX))
      ctx.fail(obj, what, " ", v, hi == DBL_MAX ? cat(" must be >= ", lo) : cat(" is outside [", lo, ", ", hi, "]"));
    return float(v);
  }
};

// An extension object, or nullptr. tinygltf turns an empty "{}" into a null Value.
const tinygltf::Value* extension(const MatCtx& mc, const tinygltf::Material& m, const char* ext) {
  const auto it = m.extensions.find(ext);
  if (it == m.extensions.end()) return nullptr;
  if (it->second.Type() == tinygltf::NULL_TYPE) return &it->second;
  if (!it->second.IsObject()) mc.ctx.fail(mc.obj, ext, " is not an object");
  return &it->second;
}

// ext.key as a number in [lo, hi], or fallback when absent.
float ext_number(const MatCtx& mc, const tinygltf::Value* ext, const char* ext_name, const char* key,
                 float fallback, double lo, double hi) {
  if (!ext || !ext->IsObject() || !ext->Has(key)) return fallback;
  const tinygltf::Value& v = ext->Get(key);
  if (!v.IsNumber()) mc.ctx.fail(mc.obj, ext_name, ".", key, " is not a number");
  return mc.number(cat(ext_name, ".", key), v.GetNumberAsDouble(), lo, hi);
}

glm::vec3 ext_vec3(const MatCtx& mc, const tinygltf::Value* ext, const char* ext_name, const char* key,
                   glm::vec3 fallback, double lo, double hi) {
  if (!ext || !ext->IsObject() || !ext->Has(key)) return fallback;
  const tinygltf::Value& v = ext->Get(key);
  if (!v.IsArray() || v.ArrayLen() != 3) mc.ctx.fail(mc.obj, ext_name, ".", key, " needs 3 numbers");
  glm::vec3 out;
  for (int i = 0; i < 3; ++i) {
    const tinygltf::Value& c = v.Get(i);
    if (!c.IsNumber()) mc.ctx.fail(mc.obj, ext_name, ".", key, " holds a non-number");
    out[i] = mc.number(cat(ext_name, ".", key, "[", i, "]"), c.GetNumberAsDouble(), lo, hi);
  }
  return out;
}

// Decodes the image behind texture `index` to RGBA8 (tinygltf gives 8 or 16
// bits and 1-4 channels).
Texture decode(const Ctx& ctx, const tinygltf::Model& m, int index) {
  const tinygltf::Texture& t = m.textures[std::size_t(index)];
  if (t.source < 0) ctx.fail(name("texture", index), "has no image source");
  const tinygltf::Image& img = m.images[std::size_t(t.source)];
  const std::string obj = name("image", t.source);
  if (img.image.empty() || img.width <= 0 || img.height <= 0)
    ctx.fail(obj, "could not be loaded or decoded", img.uri.empty() ? "" : cat(" ('", img.uri, "')"));
  const int comp = img.component, bytes = img.bits / 8;
  if (comp < 1 || comp > 4 || (bytes != 1 && bytes != 2)) ctx.fail(obj, "unsupported pixel format");
  const std::uint64_t pixels = std::uint64_t(img.width) * std::uint64_t(img.height);
  if (img.image.size() != pixels * std::uint64_t(comp * bytes)) ctx.fail(obj, "decoded size mismatch");

  Texture out;
  out.name = !img.name.empty() ? img.name : !t.name.empty() ? t.name : img.uri;
  if (out.name.rfind("data:", 0) == 0) out.name.clear();  // no base64 blobs as names
  out.width = img.width;
  out.height = img.height;
  out.rgba8.resize(std::size_t(pixels) * 4);
  const unsigned char* src = img.image.data();
  auto channel = [&](std::size_t px, int c) -> std::uint8_t {
    const unsigned char* p = src + (px * std::size_t(comp) + std::size_t(c)) * std::size_t(bytes);
    if (bytes == 1) return p[0];
    std::uint16_t u;
    std::memcpy(&u, p, 2);
    return std::uint8_t((std::uint32_t(u) * 255u + 32767u) / 65535u);
  };
  for (std::size_t px = 0; px < pixels; ++px) {
    std::uint8_t* d = &out.rgba8[px * 4];
    if (comp <= 2) {  // grey (+ alpha)
      d[0] = d[1] = d[2] = channel(px, 0);
      d[3] = comp == 2 ? channel(px, 1) : 255;
    } else {
      for (int c = 0; c < 3; ++c) d[c] = channel(px, c);
      d[3] = comp == 4 ? channel(px, 3) : 255;
    }
  }
  return out;
}

// glTF sampler wrap codes (GL enums).
Wrap wrap_of(const Ctx& ctx, int sampler_index, int code, const char* which) {
  switch (code) {
    case 10497: return Wrap::Repeat;
    case 33071: return Wrap::Clamp;
    case 33648: return Wrap::Mirror;
  }
  ctx.fail(name("sampler", std::size_t(sampler_index)), which, " ", code,
           " is not REPEAT (10497), CLAMP_TO_EDGE (33071) or MIRRORED_REPEAT (33648)");
}

// Decoded images (one decode per glTF image) and the Scene textures made of
// them with each sampler's addressing.
struct Textures {
  const Ctx& ctx;
  const tinygltf::Model& model;
  Scene* scene;
  std::map<int, Texture> decoded;                        // glTF image -> pixels
  std::map<std::tuple<int, Wrap, Wrap>, int> made;       // (image, wrap s, wrap t) -> Scene::textures

  int texture(int gltf_texture) {
    const tinygltf::Texture& t = model.textures[std::size_t(gltf_texture)];
    Wrap ws = Wrap::Repeat, wt = Wrap::Repeat;
    if (t.sampler >= 0) {
      const tinygltf::Sampler& smp = model.samplers[std::size_t(t.sampler)];
      ws = wrap_of(ctx, t.sampler, smp.wrapS, "wrapS");
      wt = wrap_of(ctx, t.sampler, smp.wrapT, "wrapT");
    }
    const auto key = std::make_tuple(t.source, ws, wt);
    const auto it = made.find(key);
    if (it != made.end()) return it->second;
    auto d = decoded.find(t.source);
    if (d == decoded.end()) d = decoded.emplace(t.source, decode(ctx, model, gltf_texture)).first;
    Texture tex = d->second;
    tex.wrap_s = ws;
    tex.wrap_t = wt;
    scene->textures.push_back(std::move(tex));
    return made[key] = int(scene->textures.size() - 1);
  }
};

// A textureInfo (index, texCoord, extensions) into a TextureRef, with
// KHR_texture_transform.
TextureRef texture_ref(const MatCtx& mc, Textures& textures, int index, int texcoord,
                       const tinygltf::ExtensionMap& extensions, const char* role) {
  TextureRef r;
  if (index < 0) return r;
  r.texture = textures.texture(index);
  r.texcoord = texcoord;
  const auto it = extensions.find("KHR_texture_transform");
  if (it != extensions.end() && it->second.IsObject()) {
    const tinygltf::Value& x = it->second;
    const std::string what = cat(role, ".KHR_texture_transform");
    auto num = [&](const tinygltf::Value& v, const std::string& key) {
      if (!v.IsNumber()) mc.ctx.fail(mc.obj, what, ".", key, " is not a number");
      return mc.number(cat(what, ".", key), v.GetNumberAsDouble(), -FLT_MAX, FLT_MAX);
    };
    auto vec2 = [&](const char* key, glm::vec2 fallback) {
      if (!x.Has(key)) return fallback;
      const tinygltf::Value& v = x.Get(key);
      if (!v.IsArray() || v.ArrayLen() != 2) mc.ctx.fail(mc.obj, what, ".", key, " needs 2 numbers");
      return glm::vec2(num(v.Get(0), cat(key, "[0]")), num(v.Get(1), cat(key, "[1]")));
    };
    const glm::vec2 offset = vec2("offset", glm::vec2(0.0f)), scale = vec2("scale", glm::vec2(1.0f));
    const float rot = x.Has("rotation") ? num(x.Get("rotation"), "rotation") : 0.0f;
    if (x.Has("texCoord")) {
      const tinygltf::Value& v = x.Get("texCoord");
      if (!v.IsNumber()) mc.ctx.fail(mc.obj, what, ".texCoord is not a number");
      r.texcoord = int(v.GetNumberAsDouble());
    }
    // uv' = offset + R scale uv, R turning the UVs counter-clockwise as the
    // extension's example reads (offset [0, 1], rotation pi/2, scale 0.5:
    // the lower-left quadrant, turned): u' = c u + s v, v' = -s u + c v.
    const float c = std::cos(rot), sn = std::sin(rot);
    r.row_u = glm::vec3(c * scale.x, sn * scale.y, offset.x);
    r.row_v = glm::vec3(-sn * scale.x, c * scale.y, offset.y);
  }
  if (r.texcoord < 0 || r.texcoord > 1)
    mc.ctx.fail(mc.obj, role, " uses TEXCOORD_", r.texcoord, " (vsl reads TEXCOORD_0 and TEXCOORD_1)");
  return r;
}

// Material extensions vsl reads, and those it loads but cannot model, with
// what it does instead (one warning per material and extension).
const std::map<std::string, const char*>& approximated() {
  static const std::map<std::string, const char*> m = {
      {"KHR_materials_transmission", "rendered opaque"},
      {"KHR_materials_volume", "no volume: rendered as a surface"},
      {"KHR_materials_clearcoat", "no clearcoat layer: the base layer alone"},
      {"KHR_materials_sheen", "no sheen lobe"},
      {"KHR_materials_iridescence", "no thin-film iridescence"},
      {"KHR_materials_dispersion", "no dispersion"},
      {"KHR_materials_diffuse_transmission", "rendered opaque"},
      {"KHR_materials_unlit", "lit like any metallic-roughness material"},
      {"KHR_materials_pbrSpecularGlossiness", "its metallic-roughness fallback is used"},
      {"KHR_materials_variants", "the default material is used"},
  };
  return m;
}

}  // namespace

void convert_materials(const Ctx& ctx, const tinygltf::Model& model, Scene* scene) {
  Textures textures{ctx, model, scene, {}, {}};
  for (std::size_t i = 0; i < model.materials.size(); ++i) {
    const tinygltf::Material& g = model.materials[i];
    const MatCtx mc{ctx, name("material", i)};
    const tinygltf::PbrMetallicRoughness& pbr = g.pbrMetallicRoughness;
    Material m;
    m.name = g.name;
    if (pbr.baseColorFactor.size() != 4) ctx.fail(mc.obj, "baseColorFactor needs 4 numbers");
    for (int c = 0; c < 4; ++c)
      m.base_color[c] = mc.number(cat("baseColorFactor[", c, "]"), pbr.baseColorFactor[std::size_t(c)], 0, 1);
    m.metallic = mc.number("metallicFactor", pbr.metallicFactor, 0, 1);
    m.roughness = mc.number("roughnessFactor", pbr.roughnessFactor, 0, 1);
    if (g.emissiveFactor.size() != 3) ctx.fail(mc.obj, "emissiveFactor needs 3 numbers");
    glm::vec3 emissive;
    for (int c = 0; c < 3; ++c)
      emissive[c] = mc.number(cat("emissiveFactor[", c, "]"), g.emissiveFactor[std::size_t(c)], 0, 1);
    m.double_sided = g.doubleSided;

    const char* kStrength = "KHR_materials_emissive_strength";
    const float strength = ext_number(mc, extension(mc, g, kStrength), kStrength, "emissiveStrength", 1.0f, 0, DBL_MAX);
    m.emission = emissive * strength;
    if (!std::isfinite(m.emission.x + m.emission.y + m.emission.z))
      ctx.fail(mc.obj, "emission overflows float");

    const char* kAniso = "KHR_materials_anisotropy";
    const tinygltf::Value* aniso = extension(mc, g, kAniso);
    m.anisotropy_strength = ext_number(mc, aniso, kAniso, "anisotropyStrength", 0.0f, 0, 1);
    m.anisotropy_rotation = ext_number(mc, aniso, kAniso, "anisotropyRotation", 0.0f, -FLT_MAX, FLT_MAX);

    const char* kIor = "KHR_materials_ior";
    m.ior = ext_number(mc, extension(mc, g, kIor), kIor, "ior", 1.5f, 0, DBL_MAX);
    if (m.ior != 0.0f && m.ior < 1.0f) ctx.fail(mc.obj, kIor, ".ior ", m.ior, " must be 0 or >= 1");

    const char* kSpec = "KHR_materials_specular";
    const tinygltf::Value* spec = extension(mc, g, kSpec);
    m.specular = ext_number(mc, spec, kSpec, "specularFactor", 1.0f, 0, 1);
    m.specular_color = ext_vec3(mc, spec, kSpec, "specularColorFactor", glm::vec3(1.0f), 0, DBL_MAX);

    m.base_color_texture = texture_ref(mc, textures, pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                                       pbr.baseColorTexture.extensions, "baseColorTexture");
    m.metallic_roughness_texture =
        texture_ref(mc, textures, pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                    pbr.metallicRoughnessTexture.extensions, "metallicRoughnessTexture");
    m.normal_texture = texture_ref(mc, textures, g.normalTexture.index, g.normalTexture.texCoord,
                                   g.normalTexture.extensions, "normalTexture");
    m.normal_scale = mc.number("normalTexture.scale", g.normalTexture.scale, -FLT_MAX, FLT_MAX);
    m.emissive_texture = texture_ref(mc, textures, g.emissiveTexture.index, g.emissiveTexture.texCoord,
                                     g.emissiveTexture.extensions, "emissiveTexture");
    // occlusionTexture: baked ambient occlusion has no place in global
    // illumination (the renderer computes occlusion); ignored (README).

    if (g.alphaMode == "MASK") {
      m.alpha_mode = AlphaMode::Mask;
      m.alpha_cutoff = mc.number("alphaCutoff", g.alphaCutoff, 0, DBL_MAX);
    } else if (g.alphaMode == "BLEND") {
      m.alpha_mode = AlphaMode::Blend;
    } else if (g.alphaMode != "OPAQUE" && !g.alphaMode.empty()) {
      ctx.fail(mc.obj, "alphaMode '", g.alphaMode, "' is not OPAQUE, MASK or BLEND");
    }

    const std::string shown = g.name.empty() ? mc.obj : cat(mc.obj, " '", g.name, "'");
    for (const auto& [ext, value] : g.extensions) {
      const auto it = approximated().find(ext);
      if (it != approximated().end())
        scene->warnings.push_back(cat(ctx.path, ": ", shown, ": ", ext, " is not modelled: ", it->second));
    }
    if (m.alpha_mode == AlphaMode::Blend)
      scene->warnings.push_back(cat(ctx.path, ": ", shown,
                                    ": alphaMode BLEND is rendered as MASK at alpha 0.5 (no transparency)"));
    scene->materials.push_back(m);
  }
}

}  // namespace vsl::gltf
