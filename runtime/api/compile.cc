// Compile(): front end, numeric model, GLSL writer and glslang behind the public header, and
// the conversions of the libraries' types to the public structs.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "backend/glsl/writer.h"
#include "backend/reflection.h"
#include "backend/spirv/compiler.h"
#include "frontend/bytecode/input.h"
#include "frontend/bytecode/reader.h"
#include "frontend/bytecode/writer.h"
#include "frontend/diagnostics.h"
#include "frontend/frontend.h"
#include "frontend/ir/printer.h"
#include "frontend/lexer.h"
#include "frontend/parser_codes.h"
#include "ps1x/ps1x_compile.h"
#include "runtime/api/internal.h"
#include "runtime/texture/fetch_range.h"

namespace ps1x {
namespace {

// Diagnostic codes of the embedding API (options that do not fit the shader).
constexpr uint16_t kInvalidPrecision = 5001;
constexpr uint16_t kInvalidProjection = 5002;
constexpr uint16_t kSkippedValidation = 5003;
constexpr uint16_t kInvalidNumericProfile = 5004;
constexpr uint16_t kInvalidLayout = 5007;
constexpr uint16_t kInvalidPostShader = 5009;
constexpr uint16_t kInvalidKnownInput = 5010;
// E5005 (out of memory) and E5006 (another exception) are the codes of Stopped() below, which
// builds its message without the Diagnostics machinery.

// The front end's limit on shader text (frontend/frontend.cc), checked here before the text
// is copied into a SourceFile and its lines are indexed.
constexpr size_t kMaxSourceBytes = size_t(64) << 20;

Message::Severity ToPublic(Severity s) {
  switch (s) {
    case Severity::kError:
      return Message::Severity::kError;
    case Severity::kWarning:
      return Message::Severity::kWarning;
    case Severity::kNote:
      return Message::Severity::kNote;
  }
  return Message::Severity::kError;
}

Message Locate(const SourceFile& file, Message::Severity severity, Span span, std::string text) {
  Message m;
  m.severity = severity;
  SourceOrigin origin = file.Origin(span.begin);
  m.file = origin.file->name();
  LineCol lc = origin.file->Locate(origin.offset);
  m.line = lc.line;
  m.column = lc.column;
  m.begin = origin.offset;
  SourceOrigin end = file.Origin(span.end);
  m.end = end.file == origin.file && end.offset >= origin.offset ? end.offset : origin.offset;
  m.text = std::move(text);
  if (file.IsListing()) m.stream_offset = file.StreamOffset(lc.line);
  return m;
}

void FillDiagnostics(const SourceFile& file, const Diagnostics& diags, CompileResult* out) {
  std::vector<const Diagnostic*> sorted;
  for (const Diagnostic& d : diags.list()) sorted.push_back(&d);
  std::stable_sort(sorted.begin(), sorted.end(), [](const Diagnostic* a, const Diagnostic* b) {
    return a->span.begin < b->span.begin;
  });
  out->messages.clear();
  for (const Diagnostic* d : sorted) {
    Message m = Locate(file, ToPublic(d->severity), d->span, d->message);
    m.code = CodeName(*d);
    for (const SourceOrigin& from : file.IncludedFrom(file.Origin(d->span.begin))) {
      Message note;
      note.severity = Message::Severity::kNote;
      note.file = from.file->name();
      LineCol at = from.file->Locate(from.offset);
      note.line = at.line;
      note.column = at.column;
      note.text = "in the file included from here";
      m.notes.push_back(std::move(note));
    }
    for (const DiagnosticNote& n : d->notes)
      m.notes.push_back(Locate(file, Message::Severity::kNote, n.span, n.message));
    out->messages.push_back(std::move(m));
  }
  out->diagnostics = diags.Format(file);
  out->errors = diags.error_count();
  out->warnings = diags.warning_count();
}

// The version a failed compile had read: the first token of the text, when it is a version
// line the parser accepts ("ps.1.4", "ps_1_1"); else 0.
int VersionOfText(const SourceFile& file) {
  Diagnostics scratch;
  Lexer lexer(file.text(), scratch);
  Token tok = lexer.Next();
  while (tok.kind == TokenKind::kNewline) tok = lexer.Next();
  if (tok.kind != TokenKind::kIdentifier) return 0;
  std::string v = ToLowerAscii(tok.text);
  if (v.size() != 6 || v[0] != 'p' || v[1] != 's' || (v[2] != '.' && v[2] != '_') || v[4] != v[2] ||
      v[3] != '1' || v[5] < '0' || v[5] > '4')
    return 0;
  return 10 + (v[5] - '0');
}

// The version of a token stream whose first token is a ps.1.0-1.4 version token
// (D3DPS_VERSION: 0xFFFF0000 | major << 8 | minor); else 0.
int VersionOfToken(std::optional<uint32_t> first) {
  if (!first || (*first & 0xFFFF0000u) != 0xFFFF0000u) return 0;
  uint32_t major = (*first >> 8) & 0xFF, minor = *first & 0xFF;
  return major == 1 && minor <= 4 ? int(10 + minor) : 0;
}

// The result of a compile an exception stopped: one error at line 1 of the file.
CompileResult Stopped(std::string_view file_name, api::Failure failure) {
  CompileResult r;
  Message m;
  m.code = failure.out_of_memory ? "E5005" : "E5006";
  m.file = std::string(file_name);
  m.text = std::move(failure.sentence);
  r.diagnostics = m.file + ":1:1: error: " + m.text + " [" + m.code + "]\n";
  r.messages.push_back(std::move(m));
  r.errors = 1;
  return r;
}

// Runs a compile through api::Guard.
template <typename Body>
CompileResult GuardCompile(std::string_view file_name, Body&& body) noexcept {
  return api::Guard([&] { return "compiling '" + std::string(file_name) + "'"; }, body,
                    [&](api::Failure f) { return Stopped(file_name, std::move(f)); },
                    [] {
                      CompileResult r;
                      r.errors = 1;
                      return r;
                    });
}

}  // namespace

const char* VersionString() noexcept {
  return "0.1.0";
}

const StageInfo* Reflection::FindStage(int stage) const noexcept {
  for (const StageInfo& s : stages)
    if (s.stage == stage) return &s;
  return nullptr;
}

const InputInfo* Reflection::FindInput(std::string_view name) const noexcept {
  for (const InputInfo& i : inputs)
    if (i.name == name) return &i;
  return nullptr;
}

bool Reflection::ReadsConstant(int index) const noexcept {
  return std::any_of(constants.begin(), constants.end(),
                     [index](const ConstantInfo& c) { return c.index == index; });
}

namespace {

FrontendOptions ToFrontend(const CompileOptions& options) {
  FrontendOptions frontend;
  frontend.validate.strict_d9 = options.strict;
  frontend.skip_validation = options.skip_validation;
  for (const MacroDefine& d : options.defines)
    frontend.preprocess.defines.push_back({d.name, d.value});
  frontend.preprocess.include_dirs = options.include_dirs;
  if (options.include)
    frontend.preprocess.include = [include = options.include](
                                      const std::string& name, bool system,
                                      const std::string& includer) -> Result<IncludedFile> {
      IncludedFile file;
      std::string error;
      if (!include(name, system, includer, &file.path, &file.text, &error))
        return Error{ErrorKind::kIo, error};
      return file;
    };
  return frontend;
}

// The first known input with a component that is not finite ("known_colors[1].z"), or "".
std::string NonFiniteKnownInput(const CompileOptions& options) {
  auto check = [](const char* name, const auto& values) -> std::string {
    for (size_t i = 0; i < values.size(); ++i)
      if (values[i])
        for (size_t c = 0; c < 4; ++c)
          if (!std::isfinite((*values[i])[c]))
            return std::string(name) + "[" + std::to_string(i) + "]." + "xyzw"[c];
    return "";
  };
  std::string bad = check("known_colors", options.known_colors);
  return bad.empty() ? check("known_texcoords", options.known_texcoords) : bad;
}

// What the options state of every draw, as the value analysis takes it (sem::DrawFacts).
sem::DrawFacts FactsOf(const CompileOptions& options, const NumericModel& model) {
  sem::DrawFacts facts;
  facts.colors = options.known_colors;
  facts.texcoords = options.known_texcoords;
  for (size_t s = 0; s < facts.fetch.size(); ++s) {
    const std::optional<KnownStage>& k = options.known_stages[s];
    if (!k) continue;
    const tex::SamplerState sampler = api::ToSampler(k->filter, k->address, k->border);
    const auto format = tex::TexelFormat(k->format);
    facts.fetch[s] = tex::FetchRange(&format, sampler, model);
  }
  return facts;
}

// Everything after the front end, for text and token input alike. `file` is the text or the
// token stream's listing that the diagnostics point into.
// `version_code` is the version read before an error (0 when none was).
CompileResult Finish(std::shared_ptr<const SourceFile> file, std::optional<ir::Program> parsed,
                     Diagnostics& diags, const CompileOptions& options, int version_code) {
  CompileResult result;
  result.version_code = version_code;
  if (!parsed || diags.HasErrors()) {
    FillDiagnostics(*file, diags, &result);
    return result;
  }
  auto shader = std::make_shared<Shader>();
  shader->layout = options.layout;
  shader->optimize = options.optimize;
  shader->constants = options.constants;
  shader->known_colors = options.known_colors;
  shader->known_texcoords = options.known_texcoords;
  shader->known_stages = options.known_stages;
  shader->source = file;
  shader->program = std::move(*parsed);
  const ir::Program& program = shader->program;
  result.version_code = program.version.code();
  result.bytecode_error = bytecode::EncodingProblem(program);
  if (result.bytecode_error.empty()) result.bytecode = bytecode::Write(program);
  if (options.skip_validation && options.emit_glsl) {
    diags.AddError(program.version_span, kSkippedValidation,
                   "a program read with skip_validation cannot be translated; turn emit_glsl "
                   "off or validate it");
    FillDiagnostics(*file, diags, &result);
    return result;
  }

  if (options.numeric) {
    std::string why;
    std::optional<NumericModel> m = api::CheckedModel(*options.numeric, result.version_code, &why);
    if (!m) {
      diags.AddError(program.version_span, kInvalidNumericProfile,
                     "invalid CompileOptions::numeric: " + why);
      FillDiagnostics(*file, diags, &result);
      return result;
    }
    shader->model = *m;
  } else {
    Result<NumericModel> m = ResolveNumericModel(options.precision, result.version_code);
    if (!m) {
      diags.AddError(program.version_span, kInvalidPrecision,
                     "invalid precision '" + options.precision + "': " + m.error().message);
      FillDiagnostics(*file, diags, &result);
      return result;
    }
    shader->model = *m;
  }
  for (int s = 0; s < kNumStages; ++s) {
    uint8_t p = options.projected[size_t(s)];
    if (p != 0 && p != 2 && p != 3 && p != 4) {
      diags.AddError(program.version_span, kInvalidProjection,
                     "the projection count of stage " + std::to_string(s) +
                         " must be 0 (off), 2, 3 or 4, not " + std::to_string(p));
      FillDiagnostics(*file, diags, &result);
      return result;
    }
    shader->variant.type[size_t(s)] = options.texture_types[size_t(s)];
    shader->variant.projected[size_t(s)] = p;
  }
  const backend::Layout layout = api::FromPublic(options.layout);
  if (Status checked = backend::CheckLayout(layout, options.layout.max_push_constant_size);
      !checked) {
    diags.AddError(program.version_span, kInvalidLayout,
                   "invalid CompileOptions::layout: " + checked.error().message);
    FillDiagnostics(*file, diags, &result);
    return result;
  }
  const backend::PostShader post{static_cast<backend::AlphaFunc>(options.alpha_func),
                                 static_cast<backend::FogMode>(options.fog)};
  if (Status checked = backend::CheckPostShader(layout, post); !checked) {
    diags.AddError(program.version_span, kInvalidPostShader,
                   "invalid CompileOptions alpha test or fog: " + checked.error().message);
    FillDiagnostics(*file, diags, &result);
    return result;
  }
  shader->post = post;
  if (std::string bad = NonFiniteKnownInput(options); !bad.empty()) {
    diags.AddError(program.version_span, kInvalidKnownInput,
                   "CompileOptions::" + bad +
                       " is not finite; an input known when compiling must be a finite value");
    FillDiagnostics(*file, diags, &result);
    return result;
  }
  result.numeric = api::ToPublic(shader->model);
  result.ir = ir::Print(program);

  if (options.emit_glsl) {
    glsl::Options glsl_options;
    glsl_options.model = shader->model;
    glsl_options.variant = shader->variant;
    glsl_options.layout = layout;
    glsl_options.optimize = options.optimize;
    glsl_options.post = post;
    glsl_options.constants = options.constants;
    glsl_options.facts = FactsOf(options, shader->model);
    std::optional<glsl::Output> generated = glsl::Generate(program, glsl_options, diags);
    if (!generated) {
      FillDiagnostics(*file, diags, &result);
      return result;
    }
    result.glsl = std::move(generated->glsl);
    result.reflection = api::ToPublic(generated->reflection);
    result.reflection_json = backend::ReflectionToJson(generated->reflection);
    shader->reflection = std::move(generated->reflection);
    if (options.emit_spirv) {
      spirv::CompileOptions spirv_options;
      spirv_options.validate = options.validate_spirv;
      auto words = spirv::CompileFragment(result.glsl, spirv_options, diags, program.version_span);
      if (!words) {
        FillDiagnostics(*file, diags, &result);
        return result;
      }
      result.spirv = *words;
      shader->spirv = std::move(*words);
    }
  }
  FillDiagnostics(*file, diags, &result);
  result.shader = std::move(shader);
  return result;
}

CompileResult FinishBytecode(bytecode::ReadResult read, const CompileOptions& options,
                             int version_code) {
  CompileResult result =
      Finish(read.listing, std::move(read.program), read.diagnostics, options, version_code);
  for (bytecode::Comment& c : read.comments) result.comments.push_back(std::move(c.payload));
  return result;
}

}  // namespace

CompileResult Compile(std::string_view source, std::string_view file_name,
                      const CompileOptions& options) noexcept {
  return GuardCompile(file_name, [&] {
    if (source.size() > kMaxSourceBytes) {
      // Rejected before anything is copied: the diagnostic points into an empty text.
      auto empty = std::make_shared<SourceFile>(std::string(file_name), std::string());
      Diagnostics diags;
      diags.AddError({0, 0}, parse_codes::kSourceTooLarge,
                     "the shader source is larger than 64 MiB");
      return Finish(empty, std::nullopt, diags, options, 0);
    }
    auto file = std::make_shared<SourceFile>(std::string(file_name), std::string(source));
    FrontendResult parsed = CompileText(*file, ToFrontend(options));
    // Spans refer to the preprocessed text when the preprocessor ran.
    std::shared_ptr<const SourceFile> spans = parsed.preprocessed ? parsed.preprocessed : file;
    int version = parsed.program ? parsed.program->version.code() : VersionOfText(*spans);
    return Finish(spans, std::move(parsed.program), parsed.diagnostics, options, version);
  });
}

CompileResult CompileBytecode(std::span<const uint32_t> tokens, std::string_view file_name,
                              const CompileOptions& options) noexcept {
  return GuardCompile(file_name, [&] {
    std::optional<uint32_t> first;
    if (!tokens.empty()) first = tokens[0];
    return FinishBytecode(bytecode::Read(std::string(file_name), tokens, ToFrontend(options)),
                          options, VersionOfToken(first));
  });
}

CompileResult CompileBytecode(std::span<const std::byte> bytes, std::string_view file_name,
                              const CompileOptions& options) noexcept {
  return GuardCompile(file_name, [&] {
    std::optional<uint32_t> first;
    if (bytes.size() >= 4 && bytes.size() % 4 == 0)
      first = uint32_t(bytes[0]) | uint32_t(bytes[1]) << 8 | uint32_t(bytes[2]) << 16 |
              uint32_t(bytes[3]) << 24;
    std::string_view view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    return FinishBytecode(bytecode::ReadBytes(std::string(file_name), view, ToFrontend(options)),
                          options, VersionOfToken(first));
  });
}

CompileResult CompileInput(std::string_view contents, std::string_view file_name,
                           InputFormat format, const CompileOptions& options) noexcept {
  return GuardCompile(file_name, [&] {
    bytecode::CompiledInput input =
        bytecode::CompileInput(std::string(file_name), std::string(contents),
                               static_cast<bytecode::InputFormat>(format), ToFrontend(options));
    int version = 0;
    if (input.program) {
      version = input.program->version.code();
    } else if (input.format == bytecode::InputFormat::kText) {
      version = VersionOfText(*input.file);
    } else if (input.format == bytecode::InputFormat::kBytecode) {
      if (contents.size() >= 4 && contents.size() % 4 == 0)
        version = VersionOfToken(
            uint32_t(uint8_t(contents[0])) | uint32_t(uint8_t(contents[1])) << 8 |
            uint32_t(uint8_t(contents[2])) << 16 | uint32_t(uint8_t(contents[3])) << 24);
    } else {
      SourceFile hex{std::string(file_name), std::string(contents)};
      Diagnostics scratch;
      std::vector<uint32_t> tokens = bytecode::ParseHexList(hex, scratch);
      if (!tokens.empty()) version = VersionOfToken(tokens[0]);
    }
    CompileResult result =
        Finish(input.file, std::move(input.program), input.diagnostics, options, version);
    for (bytecode::Comment& c : input.comments) result.comments.push_back(std::move(c.payload));
    return result;
  });
}

std::string BytecodeHex(std::span<const uint32_t> tokens) noexcept {
  return api::Guard([] { return std::string("printing a token stream"); },
                    [&] {
                      return bytecode::ToHex({tokens.begin(), tokens.end()});
                    },
                    [](api::Failure) { return std::string(); }, [] { return std::string(); });
}

std::string BytecodeBytes(std::span<const uint32_t> tokens) noexcept {
  return api::Guard([] { return std::string("writing a token stream"); },
                    [&] {
                      return bytecode::ToBytes({tokens.begin(), tokens.end()});
                    },
                    [](api::Failure) { return std::string(); }, [] { return std::string(); });
}

std::optional<std::string> DisassembleSpirv(const std::vector<uint32_t>& words,
                                            std::string* error) noexcept {
  return api::Guard([] { return std::string("disassembling SPIR-V"); },
                    [&]() -> std::optional<std::string> {
                      auto text = spirv::Disassemble(words);
                      if (!text) {
                        if (error) *error = text.error().message;
                        return std::nullopt;
                      }
                      return std::move(text).value();
                    },
                    [&](api::Failure f) -> std::optional<std::string> {
                      if (error) *error = std::move(f.sentence);
                      return std::nullopt;
                    },
                    []() -> std::optional<std::string> { return std::nullopt; });
}

namespace api {

Reflection ToPublic(const backend::Reflection& r) {
  Reflection p;
  p.version_code = r.version_code;
  p.precision = r.precision;
  for (const backend::StageUse& s : r.stages)
    p.stages.push_back({s.stage, s.sampled, s.set, s.binding, s.type, s.projected, s.bump_matrix,
                        s.bump_luminance, s.bump_matrix_offset, s.bump_luminance_offset});
  for (const backend::ConstantUse& c : r.constants) p.constants.push_back({c.index, c.offset});
  for (const backend::InputUse& i : r.inputs) {
    InputInfo info;
    info.kind = i.kind == backend::InputUse::Kind::kColor ? InputInfo::Kind::kColor
                                                          : InputInfo::Kind::kTexcoord;
    info.index = i.index;
    info.name = i.Name();
    info.location = i.location;
    info.components = i.components;
    info.read_mask = i.read_mask;
    info.flat = i.flat;
    p.inputs.push_back(std::move(info));
  }
  p.has_uniform_block = r.has_uniform_block;
  p.uniform_set = r.uniform_set;
  p.uniform_binding = r.uniform_binding;
  p.uniform_size = r.uniform_size;
  p.has_push_constants = r.has_push_constants;
  p.constants_in_push_constants = r.constants_in_push;
  p.bump_in_push_constants = r.bump_in_push;
  p.push_constant_offset = r.push_offset;
  p.push_constant_size = r.push_size;
  p.output_location = r.output_location;
  p.output = static_cast<OutputConversion>(r.output);
  p.writes_depth = r.writes_depth;
  p.discards = r.MayDiscard();
  p.alpha_func = static_cast<AlphaFunc>(r.post.modes.alpha);
  p.fog = static_cast<FogMode>(r.post.modes.fog);
  p.alpha_ref_offset = r.post.alpha_ref_offset;
  p.fog_color_offset = r.post.fog_color_offset;
  p.fog_params_offset = r.post.fog_params_offset;
  p.fog_location = r.post.fog_location;
  return p;
}

backend::Layout FromPublic(const ResourceLayout& l) {
  backend::Layout b;
  for (int s = 0; s < kNumStages; ++s)
    b.textures[size_t(s)] = {l.textures[size_t(s)].set, l.textures[size_t(s)].binding};
  b.uniforms = {l.uniforms.set, l.uniforms.binding};
  b.push_constants = l.push_constants;
  b.bump_in_push_constants = l.bump_in_push_constants;
  b.push_offset = l.push_constant_offset;
  b.input_base = l.input_location_base;
  b.flat_colors = l.flat_colors;
  // Same enumerators in the same order; CheckLayout rejects a value outside them.
  b.output = static_cast<backend::OutputConversion>(l.output);
  return b;
}

}  // namespace api
}  // namespace ps1x

static_assert(int(ps1x::OutputConversion::kNone) == int(ps1x::backend::OutputConversion::kNone));
static_assert(int(ps1x::InputFormat::kHex) == int(ps1x::bytecode::InputFormat::kHex) &&
              int(ps1x::InputFormat::kBytecode) == int(ps1x::bytecode::InputFormat::kBytecode) &&
              int(ps1x::InputFormat::kText) == int(ps1x::bytecode::InputFormat::kText));
static_assert(int(ps1x::OutputConversion::kSaturate) ==
              int(ps1x::backend::OutputConversion::kSaturate));
static_assert(int(ps1x::AlphaFunc::kAlways) == int(ps1x::backend::AlphaFunc::kAlways));
static_assert(int(ps1x::AlphaFunc::kNever) == int(ps1x::backend::AlphaFunc::kNever));
static_assert(int(ps1x::FogMode::kLinear) == int(ps1x::backend::FogMode::kLinear));
static_assert(int(ps1x::FogMode::kFactor) == int(ps1x::backend::FogMode::kFactor));
