#include "backend/reflection.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <utility>

#include "frontend/ir/analysis.h"
#include "frontend/ir/program.h"
#include "frontend/semantics/numeric_model.h"
#include "frontend/support/check.h"

namespace ps1x::backend {
namespace {

using Json = nlohmann::ordered_json;

constexpr uint8_t kXyz = 0x7;

struct Collector {
  const ir::Program& program;
  const SamplerVariant& variant;
  const Layout& layout;
  Reflection r;
  std::array<bool, kMaxConstants> defined{};
  std::array<uint8_t, 2> color_read{};
  std::array<uint8_t, kMaxStages> coord_read{};
  std::array<bool, kMaxStages> sampled{}, bump{}, lum{}, projected_use{};
  std::array<bool, kMaxConstants> const_read{};

  // Coordinate components a 1.0-1.3 fetch of `type` reads from (u, v, w).
  static uint8_t TypeMask(TextureType type) {
    switch (type) {
      case TextureType::k1d:
        return 0x1;
      case TextureType::k2d:
        return 0x3;
      case TextureType::k3d:
      case TextureType::kCube:
        return kXyz;
    }
    return kXyz;
  }

  void Run() {
    r.version_code = program.version.code();
    r.variant = variant;
    for (const ir::Constant& c : program.defs) defined[c.index] = true;
    const ir::Access access = ir::Analyze(program);
    r.discards = access.discards;
    r.writes_depth = access.writes_depth;
    for (int i = 0; i < 2; ++i) color_read[i] = access.color_read[i];
    for (int i = 0; i < kMaxConstants; ++i) const_read[i] = access.const_read[i];
    const bool ps14 = program.version.code() >= 14;
    for (int s = 0; s < kMaxStages; ++s) {
      const ir::StageAccess& a = access.stages[s];
      sampled[s] = a.sampled;
      bump[s] = a.bump_matrix;
      lum[s] = a.bump_luminance;
      coord_read[s] = a.coord_mask;
      if (a.coords_by_texture_type) coord_read[s] |= TypeMask(variant.type[s]);
      // ps.1.0-1.3: D3DTTFF_PROJECTED applies to tex and texbem's base coordinate, not to
      // cube maps (§4.4, §8.2); ps.1.4 ignores it. The divisor is read too.
      if (a.projectable_fetch && !ps14 && variant.type[s] != TextureType::kCube &&
          variant.projected[s] != 0) {
        projected_use[s] = true;
        coord_read[s] |= uint8_t(1u << (variant.projected[s] - 1));
      }
    }
    Finish();
  }

  void Finish() {
    const bool push = layout.push_constants;
    const bool bump_push = push && layout.bump_in_push_constants;
    // The block that holds the bump data and its two offsets.
    const uint32_t env_base = bump_push ? layout.push_offset + kBumpEnvOffset
                              : push    ? kBumpOnlyEnvOffset
                                        : kBumpEnvOffset;
    const uint32_t lum_base = bump_push ? layout.push_offset + kBumpLumOffset
                              : push    ? kBumpOnlyLumOffset
                                        : kBumpLumOffset;
    for (int s = 0; s < kMaxStages; ++s) {
      if (!sampled[s] && !bump[s]) continue;
      StageUse use;
      use.stage = s;
      use.sampled = sampled[s];
      use.set = layout.textures[size_t(s)].set;
      use.binding = layout.textures[size_t(s)].binding;
      use.type = variant.type[s];
      use.projected = projected_use[s] ? variant.projected[s] : 0;
      use.bump_matrix = bump[s];
      use.bump_luminance = lum[s];
      if (bump[s]) use.bump_matrix_offset = env_base + 16 * uint32_t(s);
      if (lum[s]) use.bump_luminance_offset = lum_base + 16 * uint32_t(s);
      r.stages.push_back(use);
    }
    bool any_bump = false;
    for (int s = 0; s < kMaxStages; ++s) any_bump |= bump[s];
    const uint32_t const_base = push ? layout.push_offset : kConstantsOffset;
    for (int i = 0; i < kMaxConstants; ++i)
      if (const_read[i] && !defined[i]) r.constants.push_back({i, const_base + 16 * uint32_t(i)});
    const uint32_t base = layout.input_base;
    for (int i = 0; i < 2; ++i)
      if (color_read[i])
        r.inputs.push_back({InputUse::Kind::kColor, i, base + kColorInputLocation + uint32_t(i), 4,
                            color_read[i], layout.flat_colors});
    for (int i = 0; i < kMaxStages; ++i)
      if (coord_read[i])
        r.inputs.push_back({InputUse::Kind::kTexcoord, i,
                            base + kTexcoordInputLocation + uint32_t(i), 4, coord_read[i], false});
    const bool constants = !r.constants.empty();
    r.uniform_set = layout.uniforms.set;
    r.uniform_binding = layout.uniforms.binding;
    r.output = layout.output;
    if (!push) {
      r.has_uniform_block = any_bump || constants;
      r.uniform_size = !r.has_uniform_block ? 0
                       : any_bump           ? kUniformSizeWithBump
                                            : kUniformSizeConstantsOnly;
      return;
    }
    r.constants_in_push = true;
    r.bump_in_push = bump_push;
    r.has_push_constants = constants || (bump_push && any_bump);
    if (r.has_push_constants) {
      r.push_offset = layout.push_offset;
      r.push_size = bump_push && any_bump ? kUniformSizeWithBump : kUniformSizeConstantsOnly;
    }
    r.has_uniform_block = any_bump && !bump_push;
    r.uniform_size = r.has_uniform_block ? kUniformSizeBumpOnly : 0;
  }
};

std::string MaskText(uint8_t mask) {
  std::string s;
  for (int i = 0; i < 4; ++i)
    if (mask & (1u << i)) s += "xyzw"[i];
  return s;
}

const char* OutputFormatName(OutputConversion c) {
  switch (c) {
    case OutputConversion::kUnorm8:
      return "rgba8";
    case OutputConversion::kSaturate:
      return "saturate";
    case OutputConversion::kNone:
      return "float";
  }
  return "rgba8";
}

std::optional<uint8_t> ParseMask(const std::string& s) {
  uint8_t mask = 0;
  for (char c : s) {
    auto pos = std::string_view("xyzw").find(c);
    if (pos == std::string_view::npos) return std::nullopt;
    mask |= uint8_t(1u << pos);
  }
  return mask;
}

}  // namespace

std::string InputUse::Name() const {
  return (kind == Kind::kColor ? "v" : "t") + std::to_string(index);
}

const StageUse* Reflection::FindStage(int s) const {
  for (const StageUse& u : stages)
    if (u.stage == s) return &u;
  return nullptr;
}

const InputUse* Reflection::FindInput(InputUse::Kind kind, int index) const {
  for (const InputUse& u : inputs)
    if (u.kind == kind && u.index == index) return &u;
  return nullptr;
}

bool Reflection::ReadsConstant(int index) const {
  return std::any_of(constants.begin(), constants.end(),
                     [&](const ConstantUse& c) { return c.index == index; });
}

Reflection Reflect(const ir::Program& program, const NumericModel& model,
                   const SamplerVariant& variant, const Layout& layout, const PostShader& post) {
  Collector c{program, variant, layout, {}};
  c.Run();
  c.r.precision = Describe(model);
  // The post-shader uniforms follow the block's other members (creating the block when there
  // are none); the fog input follows t5.
  Reflection& r = c.r;
  r.post.modes = post;
  uint32_t end = r.has_uniform_block ? r.uniform_size : 0;
  if (post.ReadsAlphaRef()) r.post.alpha_ref_offset = std::exchange(end, end + 16);
  if (post.fog != FogMode::kOff) {
    r.post.fog_color_offset = std::exchange(end, end + 16);
    r.post.fog_location = layout.input_base + kFogInputLocation;
  }
  if (post.ReadsFogParams()) r.post.fog_params_offset = std::exchange(end, end + 16);
  if (end != 0) {
    r.has_uniform_block = true;
    r.uniform_size = end;
  }
  return r;
}

Status CheckPostShader(const Layout& layout, const PostShader& post) {
  auto fail = [](std::string sentence) { return Error{ErrorKind::kInvalidInput, sentence}; };
  if (uint8_t(post.alpha) > uint8_t(AlphaFunc::kAlways))
    return fail("alpha_func " + std::to_string(int(post.alpha)) +
                " is not a D3DCMPFUNC value (1 to 8) or off (0)");
  if (uint8_t(post.fog) > uint8_t(FogMode::kFactor))
    return fail("fog " + std::to_string(int(post.fog)) + " is not a FogMode value (0 to 4)");
  if (post.fog != FogMode::kOff && layout.output != OutputConversion::kUnorm8)
    return fail("fog blends on the RGBA8 UNORM grid and needs the layout's kUnorm8 output");
  if (post.fog != FogMode::kOff && layout.input_base + kFogInputLocation > 15)
    return fail("the fog input follows t5 at location " +
                std::to_string(uint64_t(layout.input_base) + kFogInputLocation) +
                ", beyond the 16 locations (0 to 15) Vulkan guarantees; lower input_location_base");
  // With the bump data in push constants there is otherwise no uniform block, so CheckLayout
  // did not check its slot.
  const bool uniforms = post.ReadsAlphaRef() || post.fog != FogMode::kOff;
  if (uniforms && layout.bump_in_push_constants)
    for (int s = 0; s < kMaxStages; ++s)
      if (layout.textures[size_t(s)] == layout.uniforms)
        return fail("texture stage " + std::to_string(s) +
                    " and the uniform block of the alpha-test and fog values both use set " +
                    std::to_string(layout.uniforms.set) + " binding " +
                    std::to_string(layout.uniforms.binding));
  return {};
}

Status CheckLayout(const Layout& layout, uint32_t max_push_size) {
  auto fail = [](std::string sentence) { return Error{ErrorKind::kInvalidInput, sentence}; };
  if (layout.output != OutputConversion::kUnorm8 && layout.output != OutputConversion::kSaturate &&
      layout.output != OutputConversion::kNone)
    return fail("output is not an OutputConversion value");
  if (layout.bump_in_push_constants && !layout.push_constants)
    return fail("bump_in_push_constants needs push_constants");
  // Every descriptor a shader could declare: the six stages, and the uniform block unless
  // everything it would hold is in the push-constant block.
  std::vector<std::pair<std::string, Slot>> slots;
  for (int s = 0; s < kMaxStages; ++s)
    slots.push_back({"texture stage " + std::to_string(s), layout.textures[size_t(s)]});
  if (!layout.bump_in_push_constants) slots.push_back({"the uniform block", layout.uniforms});
  for (size_t i = 0; i < slots.size(); ++i)
    for (size_t k = 0; k < i; ++k)
      if (slots[i].second == slots[k].second)
        return fail(slots[k].first + " and " + slots[i].first + " both use set " +
                    std::to_string(slots[i].second.set) + " binding " +
                    std::to_string(slots[i].second.binding));
  if (layout.push_constants) {
    if (layout.push_offset % 16 != 0)
      return fail("push_constant_offset " + std::to_string(layout.push_offset) +
                  " is not a multiple of 16, the alignment of a vec4");
    const uint64_t end = uint64_t(layout.push_offset) + layout.PushBlockSize();
    if (end > max_push_size)
      return fail(
          "the push-constant block needs bytes " + std::to_string(layout.push_offset) + " to " +
          std::to_string(end) +
          (layout.bump_in_push_constants ? " (c0-c7 and the bump-environment data)" : " (c0-c7)") +
          ", more than the " + std::to_string(max_push_size) + " of max_push_constant_size; " +
          (layout.bump_in_push_constants ? "keep the bump data in the uniform block or raise"
                                         : "lower push_constant_offset or raise") +
          " max_push_constant_size to the device's maxPushConstantsSize");
  }
  // t5, the last input, is at input_base + 7; Vulkan guarantees locations 0..15
  // (maxFragmentInputComponents >= 64).
  if (layout.input_base > 8)
    return fail("input_location_base " + std::to_string(layout.input_base) +
                " puts t5 at location " + std::to_string(uint64_t(layout.input_base) + 7) +
                ", beyond the 16 locations (0 to 15) Vulkan guarantees");
  return {};
}

std::string ReflectionToJson(const Reflection& r) {
  Json j;
  j["version"] = "ps.1." + std::to_string(r.version_code - 10);
  j["precision"] = r.precision;
  Json inputs = Json::array();
  for (const InputUse& in : r.inputs) {
    Json o = {{"name", in.Name()},
              {"location", in.location},
              {"components", in.components},
              {"read", MaskText(in.read_mask)}};
    if (in.flat) o["flat"] = true;
    inputs.push_back(std::move(o));
  }
  j["inputs"] = inputs;
  Json textures = Json::array();
  Json bumpenv = Json::array(), luminance = Json::array();
  for (const StageUse& s : r.stages) {
    textures.push_back({{"stage", s.stage},
                        {"sampled", s.sampled},
                        {"set", s.set},
                        {"binding", s.binding},
                        {"type", std::string(TextureTypeName(s.type))},
                        {"projected", s.projected},
                        {"bumpenv", s.bump_matrix},
                        {"luminance", s.bump_luminance}});
    if (s.bump_matrix) bumpenv.push_back({{"stage", s.stage}, {"offset", s.bump_matrix_offset}});
    if (s.bump_luminance)
      luminance.push_back({{"stage", s.stage}, {"offset", s.bump_luminance_offset}});
  }
  j["textures"] = textures;
  Json constants = Json::array();
  for (const ConstantUse& c : r.constants)
    constants.push_back({{"name", "c" + std::to_string(c.index)}, {"offset", c.offset}});
  j["uniforms"] = {{"present", r.has_uniform_block}, {"set", r.uniform_set},
                   {"binding", r.uniform_binding},   {"size", r.uniform_size},
                   {"constants", constants},         {"bumpenv", bumpenv},
                   {"luminance", luminance}};
  if (r.has_push_constants || r.constants_in_push)
    j["push_constants"] = {{"offset", r.push_offset},
                           {"size", r.push_size},
                           {"constants", r.constants_in_push},
                           {"bump", r.bump_in_push}};
  j["output"] = {{"location", r.output_location}, {"format", OutputFormatName(r.output)}};
  j["writes_depth"] = r.writes_depth;
  j["discards"] = r.discards;
  Json variant = Json::array();
  for (int s = 0; s < kMaxStages; ++s)
    variant.push_back({{"type", std::string(TextureTypeName(r.variant.type[s]))},
                       {"projected", r.variant.projected[s]}});
  j["variant"] = variant;
  const PostShader& post = r.post.modes;
  if (post.alpha != AlphaFunc::kOff) {
    j["alpha_test"] = {{"func", std::string(AlphaFuncName(post.alpha))}};
    if (post.ReadsAlphaRef()) j["alpha_test"]["ref_offset"] = r.post.alpha_ref_offset;
  }
  if (post.fog != FogMode::kOff) {
    j["fog"] = {{"mode", std::string(FogModeName(post.fog))},
                {"location", r.post.fog_location},
                {"color_offset", r.post.fog_color_offset}};
    if (post.ReadsFogParams()) j["fog"]["params_offset"] = r.post.fog_params_offset;
  }
  if (r.trace.present)
    j["trace"] = {{"set", r.trace.set},   {"binding", r.trace.binding},
                  {"size", r.trace.size}, {"instructions", r.trace.instructions},
                  {"x", r.trace.x},       {"y", r.trace.y}};
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

Result<Reflection> ReflectionFromJson(std::string_view text) {
  Json j = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object())
    return Error{ErrorKind::kInvalidInput, "reflection is not a JSON object"};
  // Every access below is type-checked so that malformed input is an error, not a throw.
  auto fail = [](const std::string& what) {
    return Error{ErrorKind::kInvalidInput,
                 "reflection field '" + what + "' is missing or has the wrong type"};
  };
  auto get_uint = [](const Json& o, const char* key, uint32_t* out) {
    if (!o.is_object() || !o.contains(key) || !o[key].is_number_unsigned()) return false;
    *out = o[key].get<uint32_t>();
    return true;
  };
  auto get_bool = [](const Json& o, const char* key, bool* out) {
    if (!o.is_object() || !o.contains(key) || !o[key].is_boolean()) return false;
    *out = o[key].get<bool>();
    return true;
  };
  auto get_string = [](const Json& o, const char* key, std::string* out) {
    if (!o.is_object() || !o.contains(key) || !o[key].is_string()) return false;
    *out = o[key].get<std::string>();
    return true;
  };

  Reflection r;
  std::string version;
  if (!get_string(j, "version", &version) || version.size() != 6 ||
      version.rfind("ps.1.", 0) != 0 || version[5] < '0' || version[5] > '4')
    return fail("version");
  r.version_code = 10 + (version[5] - '0');
  if (!get_string(j, "precision", &r.precision)) return fail("precision");

  if (!j.contains("inputs") || !j["inputs"].is_array()) return fail("inputs");
  for (const Json& in : j["inputs"]) {
    InputUse u;
    std::string name, read;
    uint32_t components = 0;
    if (!get_string(in, "name", &name) || name.size() != 2 || (name[0] != 'v' && name[0] != 't') ||
        name[1] < '0' || name[1] > '5')
      return fail("inputs.name");
    u.kind = name[0] == 'v' ? InputUse::Kind::kColor : InputUse::Kind::kTexcoord;
    u.index = name[1] - '0';
    if (!get_uint(in, "location", &u.location)) return fail("inputs.location");
    if (!get_uint(in, "components", &components) || components > 4)
      return fail("inputs.components");
    u.components = uint8_t(components);
    auto mask = get_string(in, "read", &read) ? ParseMask(read) : std::nullopt;
    if (!mask) return fail("inputs.read");
    u.read_mask = *mask;
    if (in.contains("flat") && !get_bool(in, "flat", &u.flat)) return fail("inputs.flat");
    r.inputs.push_back(u);
  }

  if (!j.contains("textures") || !j["textures"].is_array()) return fail("textures");
  for (const Json& t : j["textures"]) {
    StageUse s;
    uint32_t stage = 0, projected = 0;
    std::string type;
    if (!get_uint(t, "stage", &stage) || stage >= kMaxStages) return fail("textures.stage");
    s.stage = int(stage);
    if (!get_bool(t, "sampled", &s.sampled) || !get_uint(t, "set", &s.set) ||
        !get_uint(t, "binding", &s.binding) || !get_uint(t, "projected", &projected) ||
        !get_bool(t, "bumpenv", &s.bump_matrix) || !get_bool(t, "luminance", &s.bump_luminance))
      return fail("textures");
    s.projected = uint8_t(projected);
    auto parsed = get_string(t, "type", &type) ? ParseTextureType(type) : std::nullopt;
    if (!parsed) return fail("textures.type");
    s.type = *parsed;
    r.stages.push_back(s);
  }

  const Json& u = j.contains("uniforms") ? j["uniforms"] : Json();
  if (!get_bool(u, "present", &r.has_uniform_block) || !get_uint(u, "set", &r.uniform_set) ||
      !get_uint(u, "binding", &r.uniform_binding) || !get_uint(u, "size", &r.uniform_size))
    return fail("uniforms");
  for (const char* key : {"constants", "bumpenv", "luminance"})
    if (!u.contains(key) || !u[key].is_array()) return fail(std::string("uniforms.") + key);
  for (const Json& c : u["constants"]) {
    ConstantUse cu;
    std::string name;
    if (!get_string(c, "name", &name) || name.size() != 2 || name[0] != 'c' || name[1] < '0' ||
        name[1] > '7' || !get_uint(c, "offset", &cu.offset))
      return fail("uniforms.constants");
    cu.index = name[1] - '0';
    r.constants.push_back(cu);
  }
  for (const char* key : {"bumpenv", "luminance"}) {
    for (const Json& b : u[key]) {
      uint32_t stage = 0, offset = 0;
      if (!get_uint(b, "stage", &stage) || !get_uint(b, "offset", &offset))
        return fail(std::string("uniforms.") + key);
      auto it = std::find_if(r.stages.begin(), r.stages.end(),
                             [&](const StageUse& s) { return s.stage == int(stage); });
      if (it == r.stages.end()) return fail(std::string("uniforms.") + key + ".stage");
      (std::string_view(key) == "bumpenv" ? it->bump_matrix_offset : it->bump_luminance_offset) =
          offset;
    }
  }

  const Json& out = j.contains("output") ? j["output"] : Json();
  if (!get_uint(out, "location", &r.output_location)) return fail("output");
  std::string format = "rgba8";
  if (out.contains("format") && !get_string(out, "format", &format)) return fail("output.format");
  bool known_format = false;
  for (OutputConversion c :
       {OutputConversion::kUnorm8, OutputConversion::kSaturate, OutputConversion::kNone})
    if (format == OutputFormatName(c)) {
      r.output = c;
      known_format = true;
    }
  if (!known_format) return fail("output.format");
  if (j.contains("push_constants")) {
    const Json& p = j["push_constants"];
    if (!get_uint(p, "offset", &r.push_offset) || !get_uint(p, "size", &r.push_size) ||
        !get_bool(p, "constants", &r.constants_in_push) || !get_bool(p, "bump", &r.bump_in_push))
      return fail("push_constants");
    r.has_push_constants = r.push_size > 0;
  }
  if (!get_bool(j, "writes_depth", &r.writes_depth)) return fail("writes_depth");
  if (!get_bool(j, "discards", &r.discards)) return fail("discards");

  if (!j.contains("variant") || !j["variant"].is_array() || j["variant"].size() != kMaxStages)
    return fail("variant");
  for (int s = 0; s < kMaxStages; ++s) {
    const Json& v = j["variant"][s];
    std::string type;
    uint32_t projected = 0;
    auto parsed = get_string(v, "type", &type) ? ParseTextureType(type) : std::nullopt;
    if (!parsed || !get_uint(v, "projected", &projected) || projected > 4) return fail("variant");
    r.variant.type[s] = *parsed;
    r.variant.projected[s] = uint8_t(projected);
  }
  if (j.contains("alpha_test")) {
    const Json& a = j["alpha_test"];
    std::string func;
    auto parsed = get_string(a, "func", &func) ? ParseAlphaFunc(func) : std::nullopt;
    if (!parsed || *parsed == AlphaFunc::kOff) return fail("alpha_test.func");
    r.post.modes.alpha = *parsed;
    if (r.post.modes.ReadsAlphaRef() && !get_uint(a, "ref_offset", &r.post.alpha_ref_offset))
      return fail("alpha_test.ref_offset");
  }
  if (j.contains("fog")) {
    const Json& f = j["fog"];
    std::string mode;
    auto parsed = get_string(f, "mode", &mode) ? ParseFogMode(mode) : std::nullopt;
    if (!parsed || *parsed == FogMode::kOff) return fail("fog.mode");
    r.post.modes.fog = *parsed;
    if (!get_uint(f, "location", &r.post.fog_location) ||
        !get_uint(f, "color_offset", &r.post.fog_color_offset))
      return fail("fog");
    if (r.post.modes.ReadsFogParams() && !get_uint(f, "params_offset", &r.post.fog_params_offset))
      return fail("fog.params_offset");
  }
  if (j.contains("trace")) {
    const Json& t = j["trace"];
    r.trace.present = true;
    if (!get_uint(t, "set", &r.trace.set) || !get_uint(t, "binding", &r.trace.binding) ||
        !get_uint(t, "size", &r.trace.size) ||
        !get_uint(t, "instructions", &r.trace.instructions) || !get_uint(t, "x", &r.trace.x) ||
        !get_uint(t, "y", &r.trace.y))
      return fail("trace");
  }
  return r;
}

}  // namespace ps1x::backend
