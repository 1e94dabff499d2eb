// Compile(): front end, numeric model, GLSL writer and glslang behind the public header, and
// the conversions of the libraries' types to the public structs.
#include <algorithm>
#include <string>
#include <utility>

#include "backend/glsl/writer.h"
#include "backend/reflection.h"
#include "backend/spirv/compiler.h"
#include "frontend/bytecode/reader.h"
#include "frontend/bytecode/writer.h"
#include "frontend/diagnostics.h"
#include "frontend/frontend.h"
#include "frontend/ir/printer.h"
#include "ps1x/ps1x.h"
#include "runtime/api/internal.h"

namespace ps1x {
namespace {

// Diagnostic codes of the embedding API (options that do not fit the shader).
constexpr uint16_t kInvalidPrecision = 5001;
constexpr uint16_t kInvalidProjection = 5002;
constexpr uint16_t kSkippedValidation = 5003;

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

}  // namespace

const char* VersionString() {
  return "0.1.0";
}

std::optional<NumericProfile> ResolvePrecision(std::string_view precision, int version_code,
                                               std::string* error) {
  std::string why;
  std::optional<NumericModel> m = ResolveNumericModel(precision, version_code, &why);
  if (!m) {
    if (error) *error = why;
    return std::nullopt;
  }
  return api::ToPublic(*m);
}

const StageInfo* Reflection::FindStage(int stage) const {
  for (const StageInfo& s : stages)
    if (s.stage == stage) return &s;
  return nullptr;
}

const InputInfo* Reflection::FindInput(std::string_view name) const {
  for (const InputInfo& i : inputs)
    if (i.name == name) return &i;
  return nullptr;
}

bool Reflection::ReadsConstant(int index) const {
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
  frontend.preprocess.include = options.include;
  return frontend;
}

// Everything after the front end, for text and token input alike. `file` is the text or the
// token stream's listing that the diagnostics point into.
CompileResult Finish(std::shared_ptr<const SourceFile> file, std::optional<ir::Program> parsed,
                     Diagnostics& diags, const CompileOptions& options) {
  CompileResult result;
  if (!parsed || diags.HasErrors()) {
    FillDiagnostics(*file, diags, &result);
    return result;
  }
  auto shader = std::make_shared<Shader>();
  shader->source = file;
  shader->program = std::move(*parsed);
  const ir::Program& program = shader->program;
  result.version_code = program.version.code();
  if (bytecode::EncodingProblem(program).empty()) result.bytecode = bytecode::Write(program);
  if (options.skip_validation && options.emit_glsl) {
    diags.AddError(program.version_span, kSkippedValidation,
                   "a program read with skip_validation cannot be translated; turn emit_glsl "
                   "off or validate it");
    FillDiagnostics(*file, diags, &result);
    return result;
  }

  if (options.numeric) {
    shader->model = api::FromPublic(*options.numeric);
  } else {
    std::string why;
    std::optional<NumericModel> m =
        ResolveNumericModel(options.precision, result.version_code, &why);
    if (!m) {
      diags.AddError(program.version_span, kInvalidPrecision,
                     "invalid precision '" + options.precision + "': " + why);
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
  result.numeric = api::ToPublic(shader->model);
  result.ir = ir::Print(program);

  if (options.emit_glsl) {
    glsl::Options glsl_options;
    glsl_options.model = shader->model;
    glsl_options.variant = shader->variant;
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

CompileResult FinishBytecode(bytecode::ReadResult read, const CompileOptions& options) {
  CompileResult result = Finish(read.listing, std::move(read.program), read.diagnostics, options);
  for (bytecode::Comment& c : read.comments) result.comments.push_back(std::move(c.payload));
  return result;
}

}  // namespace

CompileResult Compile(std::string_view source, std::string_view file_name,
                      const CompileOptions& options) {
  auto file = std::make_shared<SourceFile>(std::string(file_name), std::string(source));
  FrontendResult parsed = CompileText(*file, ToFrontend(options));
  // Spans refer to the preprocessed text when the preprocessor ran.
  std::shared_ptr<const SourceFile> spans = parsed.preprocessed ? parsed.preprocessed : file;
  return Finish(spans, std::move(parsed.program), parsed.diagnostics, options);
}

CompileResult CompileBytecode(std::span<const uint32_t> tokens, std::string_view file_name,
                              const CompileOptions& options) {
  return FinishBytecode(bytecode::Read(std::string(file_name), tokens, ToFrontend(options)),
                        options);
}

CompileResult CompileBytecode(std::span<const std::byte> bytes, std::string_view file_name,
                              const CompileOptions& options) {
  std::string_view view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  return FinishBytecode(bytecode::ReadBytes(std::string(file_name), view, ToFrontend(options)),
                        options);
}

std::optional<std::string> DisassembleSpirv(const std::vector<uint32_t>& words,
                                            std::string* error) {
  auto text = spirv::Disassemble(words);
  if (!text) {
    if (error) *error = text.error().message;
    return std::nullopt;
  }
  return std::move(text).value();
}

namespace api {

NumericProfile ToPublic(const NumericModel& m) {
  NumericProfile p;
  p.name = m.name;
  p.clamp_range = m.clamp_range;
  p.range_min = m.range_min;
  p.range_max = m.range_max;
  p.scale = m.scale;
  p.rounding = static_cast<RoundingMode>(m.rounding);
  p.quantize_register_writes = m.quantize_register_writes;
  p.quantize_constants = m.quantize_constants;
  p.quantize_color_inputs = m.quantize_color_inputs;
  p.quantize_texture_fetches = m.quantize_texture_fetches;
  p.quantize_texcoords = m.quantize_texcoords;
  p.quirk_coissued_cnd_selects_src1 = m.quirk_coissued_cnd_selects_src1;
  p.quirk_texbeml_clamp_luminance = m.quirk_texbeml_clamp_luminance;
  return p;
}

NumericModel FromPublic(const NumericProfile& p) {
  NumericModel m;
  m.name = p.name;
  m.clamp_range = p.clamp_range;
  m.range_min = p.range_min;
  m.range_max = p.range_max;
  m.scale = p.scale;
  m.rounding = static_cast<Rounding>(p.rounding);
  m.quantize_register_writes = p.quantize_register_writes;
  m.quantize_constants = p.quantize_constants;
  m.quantize_color_inputs = p.quantize_color_inputs;
  m.quantize_texture_fetches = p.quantize_texture_fetches;
  m.quantize_texcoords = p.quantize_texcoords;
  m.quirk_coissued_cnd_selects_src1 = p.quirk_coissued_cnd_selects_src1;
  m.quirk_texbeml_clamp_luminance = p.quirk_texbeml_clamp_luminance;
  return m;
}

// The public enumerators are declared in the libraries' order.
static_assert(int(RoundingMode::kFloor) == int(Rounding::kFloor));
static_assert(int(RoundingMode::kTowardZero) == int(Rounding::kTowardZero));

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
    p.inputs.push_back(std::move(info));
  }
  p.has_uniform_block = r.has_uniform_block;
  p.uniform_set = r.uniform_set;
  p.uniform_binding = r.uniform_binding;
  p.uniform_size = r.uniform_size;
  p.output_location = r.output_location;
  p.writes_depth = r.writes_depth;
  p.discards = r.discards;
  return p;
}

}  // namespace api
}  // namespace ps1x
