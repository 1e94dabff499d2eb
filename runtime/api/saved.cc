// SaveCompiled() and LoadCompiled(): a compile result as bytes ("PS1XSHD1" format, see
// cache_format.h), read back by re-reading the program from its canonical text and
// regenerating its GLSL, so only glslang's work is saved.
#include <bit>
#include <memory>
#include <string>
#include <utility>

#include <glslang/build_info.h>

#include "backend/spirv/compiler.h"
#include "frontend/semantics/numeric_model.h"
#include "ps1x/ps1x_cache.h"
#include "runtime/api/cache_format.h"
#include "runtime/api/internal.h"
#include "runtime/api/saved.h"

namespace ps1x {
namespace {

constexpr std::string_view kMagic = "PS1XSHD1";
constexpr int kMaxNoteDepth = 4;

// What made the saved code: the ps1x version and the glslang it compiled with.
std::string BuildId() {
  return std::string("ps1x ") + VersionString() + " glslang " +
         std::to_string(GLSLANG_VERSION_MAJOR) + "." + std::to_string(GLSLANG_VERSION_MINOR) + "." +
         std::to_string(GLSLANG_VERSION_PATCH);
}

void PutMessage(api::ByteWriter& w, const Message& m, int depth) {
  w.U8(uint8_t(m.severity));
  w.Str(m.code);
  w.Str(m.file);
  w.U32(m.line);
  w.U32(m.column);
  w.U32(m.begin);
  w.U32(m.end);
  w.Str(m.text);
  w.U64(uint64_t(m.stream_offset));
  const bool notes = depth < kMaxNoteDepth;
  w.U64(notes ? m.notes.size() : 0);
  if (notes)
    for (const Message& n : m.notes) PutMessage(w, n, depth + 1);
}

Message GetMessage(api::ByteReader& r, int depth) {
  Message m;
  uint8_t severity = r.U8();
  if (severity > uint8_t(Message::Severity::kNote)) r.Reject("a bad severity");
  m.severity = Message::Severity(severity);
  m.code = r.Str();
  m.file = r.Str();
  m.line = r.U32();
  m.column = r.U32();
  m.begin = r.U32();
  m.end = r.U32();
  m.text = r.Str();
  m.stream_offset = int64_t(r.U64());
  // A message takes at least 49 bytes: a count beyond what is left fails the reader.
  uint64_t n = r.Count(49);
  if (depth >= kMaxNoteDepth && n > 0) r.Reject("notes nested too deep");
  for (uint64_t i = 0; i < n && !r.failed(); ++i) m.notes.push_back(GetMessage(r, depth + 1));
  return m;
}

void PutLayout(api::ByteWriter& w, const ResourceLayout& l) {
  for (const DescriptorSlot& t : l.textures) {
    w.U32(t.set);
    w.U32(t.binding);
  }
  w.U32(l.uniforms.set);
  w.U32(l.uniforms.binding);
  w.U8(l.push_constants);
  w.U8(l.bump_in_push_constants);
  w.U32(l.push_constant_offset);
  w.U32(l.max_push_constant_size);
  w.U32(l.input_location_base);
  w.U8(l.flat_colors);
  w.U8(uint8_t(l.output));
}

ResourceLayout GetLayout(api::ByteReader& r) {
  ResourceLayout l;
  for (DescriptorSlot& t : l.textures) {
    t.set = r.U32();
    t.binding = r.U32();
  }
  l.uniforms.set = r.U32();
  l.uniforms.binding = r.U32();
  l.push_constants = r.U8() != 0;
  l.bump_in_push_constants = r.U8() != 0;
  l.push_constant_offset = r.U32();
  l.max_push_constant_size = r.U32();
  l.input_location_base = r.U32();
  l.flat_colors = r.U8() != 0;
  l.output = OutputConversion(r.U8());  // Compile checks the value when the program is read back
  return l;
}

// Known values (constants, inputs): a byte of which are set, then each one's four floats.
template <size_t N>
void PutKnown(api::ByteWriter& w, const std::array<std::optional<Float4>, N>& values) {
  static_assert(N <= 8);
  uint8_t set = 0;
  for (size_t i = 0; i < N; ++i)
    if (values[i]) set |= uint8_t(1u << i);
  w.U8(set);
  for (const auto& v : values)
    if (v)
      for (float f : *v) w.U32(std::bit_cast<uint32_t>(f));
}

template <size_t N>
void GetKnown(api::ByteReader& r, std::array<std::optional<Float4>, N>* values) {
  const uint8_t set = r.U8();
  if (set >> N) r.Reject("a bad set of known values");
  for (size_t i = 0; i < N; ++i) {
    if (!(set & (1u << i))) continue;
    Float4 v;
    for (float& f : v) f = std::bit_cast<float>(r.U32());
    (*values)[i] = v;
  }
}

// What a saved result holds besides what re-reading its program gives back.
struct Saved {
  std::string build;
  int version_code = 0;
  std::string precision;  // Describe() of the model: every field, filter keys included
  std::array<TextureType, kNumStages> types{};
  std::array<uint8_t, kNumStages> projected{};
  ResourceLayout layout;
  bool optimize = true;
  AlphaFunc alpha_func = AlphaFunc::kOff;
  FogMode fog = FogMode::kOff;
  std::array<std::optional<Float4>, kNumConstants> constants{};
  std::array<std::optional<Float4>, kNumColors> known_colors{};
  std::array<std::optional<Float4>, kNumTexcoords> known_texcoords{};
  std::array<std::optional<KnownStage>, kNumStages> known_stages{};
  bool has_glsl = false;
  bool has_spirv = false;
  std::string ir, glsl, reflection_json, diagnostics;
  std::vector<uint32_t> spirv, bytecode;
  std::vector<std::vector<uint32_t>> comments;
  std::vector<Message> messages;
  uint64_t errors = 0, warnings = 0;
};

std::optional<Saved> Read(std::span<const std::byte> data, std::string* why) {
  api::ByteReader r(data, kMagic);
  Saved s;
  s.build = r.Str();
  if (!r.failed() && s.build != BuildId()) {
    *why = "it was saved by " + s.build + ", not by this build (" + BuildId() +
           "); compile the shader again";
    return std::nullopt;
  }
  s.version_code = int(r.U32());
  s.precision = r.Str();
  for (TextureType& t : s.types) {
    uint8_t v = r.U8();
    if (v > uint8_t(TextureType::kCube)) r.Reject("a bad texture type");
    t = TextureType(v);
  }
  for (uint8_t& p : s.projected) p = r.U8();
  s.layout = GetLayout(r);
  s.optimize = r.U8() != 0;
  const uint8_t alpha_func = r.U8(), fog = r.U8();
  if (alpha_func > uint8_t(AlphaFunc::kAlways) || fog > uint8_t(FogMode::kFactor))
    r.Reject("a bad alpha-test function or fog mode");
  s.alpha_func = AlphaFunc(alpha_func);
  s.fog = FogMode(fog);
  GetKnown(r, &s.constants);
  GetKnown(r, &s.known_colors);
  GetKnown(r, &s.known_texcoords);
  const uint8_t stages = r.U8();
  for (size_t i = 0; i < s.known_stages.size(); ++i) {
    if (!(stages & (1u << i))) continue;
    KnownStage k;
    const uint8_t format = r.U8(), filter = r.U8();
    if (format > uint8_t(TexelFormat::kRgba32f) || filter > uint8_t(Filter::kLinear))
      r.Reject("a bad known stage");
    k.format = TexelFormat(format);
    k.filter = Filter(filter);
    for (AddressMode& a : k.address) {
      const uint8_t mode = r.U8();
      if (mode > uint8_t(AddressMode::kBorder)) r.Reject("a bad address mode");
      a = AddressMode(mode);
    }
    for (float& f : k.border) f = std::bit_cast<float>(r.U32());
    s.known_stages[i] = k;
  }
  s.has_glsl = r.U8() != 0;
  s.has_spirv = r.U8() != 0;
  s.ir = r.Str();
  s.glsl = r.Str();
  s.spirv = r.Words();
  s.reflection_json = r.Str();
  s.bytecode = r.Words();
  uint64_t comments = r.Count(8);
  for (uint64_t i = 0; i < comments && !r.failed(); ++i) s.comments.push_back(r.Words());
  uint64_t messages = r.Count(49);
  for (uint64_t i = 0; i < messages && !r.failed(); ++i) s.messages.push_back(GetMessage(r, 0));
  s.diagnostics = r.Str();
  s.errors = r.U64();
  s.warnings = r.U64();
  if (!r.failed() && !r.at_end()) r.Reject("bytes after the end");
  if (r.failed()) {
    *why = r.problem() == "bad magic" || r.problem() == "too short"
               ? "it is not a shader saved by ps1x::SaveCompiled"
               : "it is damaged (" + r.problem() + ")";
    return std::nullopt;
  }
  if (s.errors != 0) {
    *why = "it is damaged (it records a failed compile)";
    return std::nullopt;
  }
  return s;
}

CompileResult Failed(std::string_view name, const std::string& why) {
  CompileResult r;
  Message m;
  m.code = "E5020";
  m.file = std::string(name);
  m.text = "cannot load the saved shader: " + why;
  r.diagnostics = m.file + ":1:1: error: " + m.text + " [" + m.code + "]\n";
  r.messages.push_back(std::move(m));
  r.errors = 1;
  return r;
}

}  // namespace

namespace api {

std::vector<std::byte> SaveResult(const CompileResult& result) {
  if (!result.ok()) return {};
  const Shader& shader = *result.shader;
  ByteWriter w(kMagic);
  w.Str(BuildId());
  w.U32(uint32_t(result.version_code));
  w.Str(Describe(shader.model));
  for (TextureType t : shader.variant.type) w.U8(uint8_t(t));
  for (uint8_t p : shader.variant.projected) w.U8(p);
  PutLayout(w, shader.layout);
  w.U8(shader.optimize);
  w.U8(uint8_t(shader.post.alpha));
  w.U8(uint8_t(shader.post.fog));
  PutKnown(w, shader.constants);
  PutKnown(w, shader.known_colors);
  PutKnown(w, shader.known_texcoords);
  uint8_t stages = 0;
  for (size_t i = 0; i < shader.known_stages.size(); ++i)
    if (shader.known_stages[i]) stages |= uint8_t(1u << i);
  w.U8(stages);
  for (const auto& k : shader.known_stages) {
    if (!k) continue;
    w.U8(uint8_t(k->format));
    w.U8(uint8_t(k->filter));
    for (AddressMode a : k->address) w.U8(uint8_t(a));
    for (float f : k->border) w.U32(std::bit_cast<uint32_t>(f));
  }
  w.U8(!result.glsl.empty());
  w.U8(!result.spirv.empty());
  w.Str(result.ir);
  w.Str(result.glsl);
  w.Words(result.spirv);
  w.Str(result.reflection_json);
  w.Words(result.bytecode);
  w.U64(result.comments.size());
  for (const std::vector<uint32_t>& c : result.comments) w.Words(c);
  w.U64(result.messages.size());
  for (const Message& m : result.messages) PutMessage(w, m, 0);
  w.Str(result.diagnostics);
  w.U64(result.errors);
  w.U64(result.warnings);
  return w.Finish();
}

CompileResult LoadResult(std::span<const std::byte> data, std::string_view name,
                         bool validate_spirv) {
  std::string why;
  std::optional<Saved> s = Read(data, &why);
  if (!s) return Failed(name, why);

  // The program, read back from its canonical text under the saved model and variant.
  CompileOptions options;
  options.precision = s->precision;
  options.texture_types = s->types;
  options.projected = s->projected;
  options.layout = s->layout;
  options.optimize = s->optimize;
  options.alpha_func = s->alpha_func;
  options.fog = s->fog;
  options.constants = s->constants;
  options.known_colors = s->known_colors;
  options.known_texcoords = s->known_texcoords;
  options.known_stages = s->known_stages;
  options.emit_glsl = s->has_glsl;
  options.emit_spirv = false;
  CompileResult r = Compile(s->ir, name, options);
  if (!r.ok() && !s->has_glsl) {
    options.skip_validation = true;  // saved from a compile that skipped validation
    r = Compile(s->ir, name, options);
  }
  if (!r.ok() || r.ir != s->ir || r.version_code != s->version_code)
    return Failed(name, "it is damaged (its program does not read back)");
  if (r.glsl != s->glsl || r.reflection_json != s->reflection_json)
    return Failed(name, "it was saved by another build of " + s->build +
                            " (this build generates different GLSL for it); compile the shader "
                            "again");
  // The token stream is regenerated from the program, not taken from the bytes.
  if (r.bytecode != s->bytecode) return Failed(name, "it is damaged (its token stream differs)");
  if (s->has_spirv) {
    if (validate_spirv) {
      if (Status valid = spirv::Validate(s->spirv); !valid)
        return Failed(name, "its SPIR-V is invalid: " + valid.error().message);
    }
    auto shader = std::make_shared<Shader>(*r.shader);
    shader->spirv = s->spirv;
    r.shader = std::move(shader);
    r.spirv = std::move(s->spirv);
  }
  r.comments = std::move(s->comments);
  r.messages = std::move(s->messages);
  r.diagnostics = std::move(s->diagnostics);
  r.errors = 0;
  r.warnings = size_t(s->warnings);
  return r;
}

}  // namespace api

std::vector<std::byte> SaveCompiled(const CompileResult& result) noexcept {
  return api::Guard([] { return std::string("saving a compiled shader"); },
                    [&] { return api::SaveResult(result); },
                    [](api::Failure) { return std::vector<std::byte>(); },
                    [] { return std::vector<std::byte>(); });
}

CompileResult LoadCompiled(std::span<const std::byte> data, std::string_view name) noexcept {
  return api::Guard([&] { return "loading '" + std::string(name) + "'"; },
                    [&] { return api::LoadResult(data, name, /*validate_spirv=*/true); },
                    [&](api::Failure f) { return Failed(name, f.sentence); },
                    [] {
                      CompileResult r;
                      r.errors = 1;
                      return r;
                    });
}

}  // namespace ps1x
