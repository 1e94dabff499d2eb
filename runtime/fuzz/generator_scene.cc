// The scene half of the generator (generator.h): inputs, constants and textures for exactly
// what a program reads, with values biased toward the places where numerics break.
#include <algorithm>
#include <cmath>
#include <string>

#include "frontend/ir/opcodes.h"
#include "frontend/ir/printer.h"
#include "runtime/fuzz/generator.h"
#include "runtime/fuzz/generator_values.h"
#include "runtime/scene/scene_loader.h"

namespace ps1x::fuzz {
namespace {

// An input or API-constant component, biased toward the extremes; NaN and infinities only
// when `allow_special`.
float ExtremeValue(Rng& rng, bool allow_special) {
  using enum ValueKind;
  static constexpr ValueKind kFinite[] = {
      kZero,       kOne, kMinusOne, kAlmostOne, kTie255,  kGrid255, kHalf,    kDenormal,
      kRangeBound, kTwo, kTie4096,  kRounded,   kRounded, kRounded, kRounded, kRounded};
  static constexpr ValueKind kWithSpecials[] = {
      kZero,       kOne,           kMinusOne, kAlmostOne, kTie255,  kGrid255, kHalf,    kDenormal,
      kRangeBound, kNanOrInfinity, kTie4096,  kRounded,   kRounded, kRounded, kRounded, kRounded};
  return BiasedValue(rng,
                     allow_special ? std::span<const ValueKind>(kWithSpecials)
                                   : std::span<const ValueKind>(kFinite),
                     1.5f);
}

nlohmann::ordered_json Number(float v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  // The shortest decimal that reads back as the same float.
  return std::stod(ir::PrintFloat(v));
}

nlohmann::ordered_json Vec(Rng& rng, bool special, float lo = -2.0f, float hi = 2.0f) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (int i = 0; i < 4; ++i) {
    float v = ExtremeValue(rng, special);
    if (!special) v = std::min(std::max(v, lo), hi);
    a.push_back(Number(v));
  }
  return a;
}

nlohmann::ordered_json InputValue(Rng& rng, bool coordinate) {
  const float lo = coordinate ? -1.5f : -0.25f, hi = coordinate ? 2.5f : 1.25f;
  if (rng.Chance(1, 3)) return Vec(rng, false, lo, hi);
  nlohmann::ordered_json g;
  g["top_left"] = Vec(rng, false, lo, hi);
  g["top_right"] = Vec(rng, false, lo, hi);
  g["bottom_left"] = Vec(rng, false, lo, hi);
  return g;
}

// What kind of texture stage `s` wants, from the instruction that samples it.
std::string StageType(const ir::Program& p, int s, Rng& rng) {
  for (size_t i = 0; i < p.instructions.size(); ++i) {
    const ir::Instruction& in = p.instructions[i];
    if (!ir::IsTexture(in.op) || !in.has_dst || in.dst.reg.index != s) continue;
    switch (ir::Info(in.op).fetch) {
      case ir::FetchUse::k3d:
        return rng.Chance(2, 3) ? "cube" : "3d";
      case ir::FetchUse::k1d:
        return rng.Chance(1, 2) ? "1d" : "2d";
      case ir::FetchUse::k2d:
        return "2d";
      case ir::FetchUse::kNone:
      case ir::FetchUse::kAny: {
        static const char* kAny[] = {"2d", "2d", "2d", "1d", "3d", "cube"};
        return kAny[rng.Below(6)];
      }
    }
  }
  return "2d";
}

// Whether stage `s` is read as a bump map (the source of texbem/texbeml/texm/...).
bool BumpSource(const ir::Program& p, int s) {
  for (const ir::Instruction& in : p.instructions)
    if ((in.op == ir::Opcode::kTexbem || in.op == ir::Opcode::kTexbeml) && in.num_src > 0 &&
        in.src[0].reg.file == ir::RegFile::kTexture && in.src[0].reg.index == s)
      return true;
  return false;
}

nlohmann::ordered_json Texture(Rng& rng, const std::string& type, bool bump,
                               const GeneratorOptions& o) {
  nlohmann::ordered_json t;
  t["type"] = type;
  static const char* kFormats[] = {"rgba8",    "rgba8",  "rgba8",  "v8u8", "q8w8v8u8",
                                   "x8l8v8u8", "l6v5u5", "v16u16", "r16",  "l16"};
  static const char* kBump[] = {"v8u8", "q8w8v8u8", "x8l8v8u8", "l6v5u5", "v16u16"};
  const std::string format =
      bump && rng.Chance(3, 4) ? kBump[rng.Below(5)] : kFormats[rng.Below(10)];
  int w = 1 + int(rng.Below(4)), h = 1 + int(rng.Below(4)), d = 1 + int(rng.Below(2));
  size_t texels = 0;
  if (type == "1d") {
    t["size"] = w;
    texels = size_t(w);
  } else if (type == "2d") {
    t["size"] = {w, h};
    texels = size_t(w * h);
  } else if (type == "3d") {
    t["size"] = {w, h, d};
    texels = size_t(w * h * d);
  } else {
    t["size"] = w;
    texels = size_t(6 * w * w);
  }
  t["format"] = format;
  struct Range {
    int n;
    int lo[4];
    int hi[4];
  };
  Range r{};
  if (format == "rgba8")
    r = {4, {0, 0, 0, 0}, {255, 255, 255, 255}};
  else if (format == "v8u8")
    r = {2, {-128, -128}, {127, 127}};
  else if (format == "q8w8v8u8")
    r = {4, {-128, -128, -128, -128}, {127, 127, 127, 127}};
  else if (format == "x8l8v8u8")
    r = {4, {-128, -128, 0, 0}, {127, 127, 255, 255}};
  else if (format == "l6v5u5")
    r = {3, {-16, -16, 0}, {15, 15, 63}};
  else if (format == "v16u16")
    r = {2, {-32768, -32768}, {32767, 32767}};
  else
    r = {1, {0}, {65535}};
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  for (size_t i = 0; i < texels; ++i) {
    nlohmann::ordered_json px = nlohmann::ordered_json::array();
    for (int c = 0; c < r.n; ++c) {
      const uint32_t k = rng.Below(6);
      const int mid = (r.lo[c] + r.hi[c]) / 2;
      const int v = k == 0   ? r.lo[c]
                    : k == 1 ? r.hi[c]
                    : k == 2 ? (r.lo[c] < 0 ? 0 : mid)
                             : r.lo[c] + int(rng.Below(uint32_t(r.hi[c] - r.lo[c] + 1)));
      px.push_back(v);
    }
    all.push_back(std::move(px));
  }
  t["texels"] = std::move(all);
  t["filter"] = int(rng.Below(100)) < o.linear_percent ? "linear" : "point";
  static const char* kAddress[] = {"wrap", "clamp", "mirror", "border"};
  t["address"] = kAddress[rng.Below(4)];
  return t;
}

}  // namespace

nlohmann::ordered_json MakeScene(const ir::Program& program, const std::string& shader, Rng& rng,
                                 const GeneratorOptions& o) {
  const scene::ShaderUse use = scene::FindShaderUse(program);
  nlohmann::ordered_json s;
  s["shader_source"] = shader;
  s["size"] = {o.width, o.height};
  nlohmann::ordered_json constants = nlohmann::ordered_json::object();
  for (int c = 0; c < 8; ++c)
    if (use.constants[c]) constants["c" + std::to_string(c)] = Vec(rng, rng.Chance(1, 6));
  if (!constants.empty()) s["constants"] = std::move(constants);
  nlohmann::ordered_json inputs = nlohmann::ordered_json::object();
  for (int v = 0; v < 2; ++v)
    if (use.colors[v]) inputs["v" + std::to_string(v)] = InputValue(rng, false);
  for (int t = 0; t < 6; ++t)
    if (use.texcoords[t]) inputs["t" + std::to_string(t)] = InputValue(rng, true);
  if (!inputs.empty()) s["inputs"] = std::move(inputs);
  nlohmann::ordered_json textures = nlohmann::ordered_json::object();
  for (int t = 0; t < 6; ++t) {
    if (!use.sampled[t] && !use.bumpenv[t]) continue;
    nlohmann::ordered_json tex =
        use.sampled[t] ? Texture(rng, StageType(program, t, rng), BumpSource(program, t), o)
                       : nlohmann::ordered_json::object();
    if (use.bumpenv[t]) {
      nlohmann::ordered_json m = nlohmann::ordered_json::array();
      for (int i = 0; i < 4; ++i) {
        const uint32_t k = rng.Below(5);
        m.push_back(k == 0   ? 0.0
                    : k == 1 ? 1.0
                    : k == 2 ? -1.0
                    : k == 3 ? 0.5
                             : std::round(rng.Uniform(-2, 2) * 100) / 100);
      }
      tex["bumpenv"] = std::move(m);
    }
    if (use.luminance[t]) {
      tex["lscale"] = rng.Chance(1, 2) ? 1.0 : std::round(rng.Uniform(-2, 4) * 100) / 100;
      tex["loffset"] = rng.Chance(1, 2) ? 0.0 : std::round(rng.Uniform(-1, 1) * 100) / 100;
    }
    if (use.projects[t] && rng.Chance(1, 4)) tex["projected"] = int(2 + rng.Below(3));
    textures[std::to_string(t)] = std::move(tex);
  }
  if (!textures.empty()) s["textures"] = std::move(textures);
  return s;
}

}  // namespace ps1x::fuzz
