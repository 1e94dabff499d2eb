// The C API of <ps1x/ps1x_c.h> over the C++ API: the handles own a CompileOptions or a
// CompileResult, the accessors copy fields into the caller's records. Every function catches
// what its own copies could throw (the C++ API itself is noexcept).
#include <algorithm>
#include <cstring>
#include <new>
#include <string>
#include <type_traits>
#include <utility>

#include "ps1x/ps1x_c.h"
#include "ps1x/ps1x_compile.h"

struct ps1x_compile_options {
  ps1x::CompileOptions options;
};

struct ps1x_compile_result {
  ps1x::CompileResult result;
};

struct ps1x_vertex_shader {
  ps1x::VertexInterface vertex;
};

namespace {

// The enums of the two APIs have the same values.
static_assert(int(ps1x::TextureType::k1d) == PS1X_TEXTURE_1D);
static_assert(int(ps1x::TextureType::k2d) == PS1X_TEXTURE_2D);
static_assert(int(ps1x::TextureType::k3d) == PS1X_TEXTURE_3D);
static_assert(int(ps1x::TextureType::kCube) == PS1X_TEXTURE_CUBE);
static_assert(int(ps1x::Message::Severity::kError) == PS1X_SEVERITY_ERROR);
static_assert(int(ps1x::Message::Severity::kWarning) == PS1X_SEVERITY_WARNING);
static_assert(int(ps1x::Message::Severity::kNote) == PS1X_SEVERITY_NOTE);
static_assert(int(ps1x::OutputConversion::kUnorm8) == PS1X_OUTPUT_UNORM8);
static_assert(int(ps1x::OutputConversion::kSaturate) == PS1X_OUTPUT_SATURATE);
static_assert(int(ps1x::OutputConversion::kNone) == PS1X_OUTPUT_NONE);
static_assert(ps1x::kNumStages == 6 && ps1x::kNumTexcoords == 6);

// Copies `full` into the caller's record: at most out->struct_size bytes, then sets
// struct_size to the number written. A record too small for struct_size itself is refused.
template <typename Record>
ps1x_status Deliver(const Record& full, Record* out) {
  static_assert(std::is_trivially_copyable_v<Record>);
  if (out == nullptr || out->struct_size < sizeof(size_t)) return PS1X_ERROR_INVALID_ARGUMENT;
  size_t n = std::min(out->struct_size, sizeof(Record));
  std::memcpy(static_cast<void*>(out), &full, n);
  out->struct_size = n;
  return PS1X_OK;
}

// Reads the caller's record `in` over `*full`: its first in->struct_size bytes (at most the
// whole record); the rest of `*full` keeps its values. A record too small for struct_size
// itself is refused.
template <typename Record>
bool Receive(const Record* in, Record* full) {
  static_assert(std::is_trivially_copyable_v<Record>);
  if (in == nullptr || in->struct_size < sizeof(size_t)) return false;
  size_t n = std::min(in->struct_size, sizeof(Record));
  std::memcpy(static_cast<void*>(full), in, n);
  full->struct_size = sizeof(Record);
  return true;
}

ps1x_resource_layout ToRecord(const ps1x::ResourceLayout& l) {
  ps1x_resource_layout r{};
  r.struct_size = sizeof(r);
  for (size_t s = 0; s < l.textures.size(); ++s)
    r.textures[s] = {l.textures[s].set, l.textures[s].binding};
  r.uniforms = {l.uniforms.set, l.uniforms.binding};
  r.push_constants = l.push_constants;
  r.bump_in_push_constants = l.bump_in_push_constants;
  r.push_constant_offset = l.push_constant_offset;
  r.max_push_constant_size = l.max_push_constant_size;
  r.input_location_base = l.input_location_base;
  r.flat_colors = l.flat_colors;
  r.output = ps1x_output_conversion(l.output);
  return r;
}

ps1x::ResourceLayout FromRecord(const ps1x_resource_layout& r) {
  ps1x::ResourceLayout l;
  for (size_t s = 0; s < l.textures.size(); ++s)
    l.textures[s] = {r.textures[s].set, r.textures[s].binding};
  l.uniforms = {r.uniforms.set, r.uniforms.binding};
  l.push_constants = r.push_constants != 0;
  l.bump_in_push_constants = r.bump_in_push_constants != 0;
  l.push_constant_offset = r.push_constant_offset;
  l.max_push_constant_size = r.max_push_constant_size;
  l.input_location_base = r.input_location_base;
  l.flat_colors = r.flat_colors != 0;
  l.output = ps1x::OutputConversion(r.output);
  return l;
}

// Runs a setter body, turning an allocation failure into a status.
template <typename Body>
ps1x_status Guarded(Body&& body) noexcept {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return PS1X_ERROR_OUT_OF_MEMORY;
  } catch (...) {
    return PS1X_ERROR_INVALID_ARGUMENT;
  }
}

ps1x_message ToRecord(const ps1x::Message& m) {
  ps1x_message r{};
  r.struct_size = sizeof(r);
  r.severity = ps1x_severity(m.severity);
  r.code = m.code.c_str();
  r.file = m.file.c_str();
  r.line = m.line;
  r.column = m.column;
  r.begin = m.begin;
  r.end = m.end;
  r.text = m.text.c_str();
  r.stream_offset = m.stream_offset;
  r.note_count = m.notes.size();
  return r;
}

const char* Text(const std::string& s, size_t* size) {
  if (size) *size = s.size();
  return s.c_str();
}

const uint32_t* Words(const std::vector<uint32_t>& w, size_t* count) {
  if (count) *count = w.size();
  return w.empty() ? nullptr : w.data();
}

const char* Empty(size_t* size) {
  if (size) *size = 0;
  return "";
}

// Whether the compile produced GLSL, and with it the reflection.
bool HasReflection(const ps1x_compile_result* r) {
  return r != nullptr && !r->result.glsl.empty();
}

ps1x_compile_result* Wrap(ps1x::CompileResult&& result) noexcept {
  return new (std::nothrow) ps1x_compile_result{std::move(result)};
}

const ps1x::CompileOptions& OptionsOf(const ps1x_compile_options* options) {
  static const ps1x::CompileOptions kDefaults;
  return options ? options->options : kDefaults;
}

}  // namespace

extern "C" {

const char* ps1x_version_string(void) {
  return ps1x::VersionString();
}

uint32_t ps1x_version(void) {
  return uint32_t(ps1x::kVersionMajor * 10000 + ps1x::kVersionMinor * 100 + ps1x::kVersionPatch);
}

uint32_t ps1x_abi_version(void) {
  return PS1X_C_ABI_VERSION;
}

const char* ps1x_status_name(ps1x_status status) {
  switch (status) {
    case PS1X_OK:
      return "ok";
    case PS1X_ERROR_INVALID_ARGUMENT:
      return "invalid-argument";
    case PS1X_ERROR_OUT_OF_MEMORY:
      return "out-of-memory";
    case PS1X_ERROR_UNAVAILABLE:
      return "unavailable";
    case PS1X_STATUS_MAX_ENUM:
      break;
  }
  return "unknown";
}

// ---------------------------------------------------------------------------------------------
// Options

ps1x_compile_options* ps1x_compile_options_create(void) {
  return new (std::nothrow) ps1x_compile_options{};
}

void ps1x_compile_options_destroy(ps1x_compile_options* options) {
  delete options;
}

ps1x_status ps1x_compile_options_set_precision(ps1x_compile_options* options,
                                               const char* precision) {
  if (!options || !precision) return PS1X_ERROR_INVALID_ARGUMENT;
  return Guarded([&] {
    options->options.precision = precision;
    return PS1X_OK;
  });
}

ps1x_status ps1x_compile_options_set_texture_type(ps1x_compile_options* options, int stage,
                                                  ps1x_texture_type type) {
  if (!options || stage < 0 || stage >= ps1x::kNumStages || int(type) < PS1X_TEXTURE_1D ||
      int(type) > PS1X_TEXTURE_CUBE)
    return PS1X_ERROR_INVALID_ARGUMENT;
  options->options.texture_types[size_t(stage)] = ps1x::TextureType(type);
  return PS1X_OK;
}

ps1x_status ps1x_compile_options_set_projected(ps1x_compile_options* options, int stage,
                                               int count) {
  if (!options || stage < 0 || stage >= ps1x::kNumStages || count < 0 || count > 255)
    return PS1X_ERROR_INVALID_ARGUMENT;
  options->options.projected[size_t(stage)] = uint8_t(count);
  return PS1X_OK;
}

ps1x_status ps1x_compile_options_set_option(ps1x_compile_options* options, ps1x_option option,
                                            int on) {
  if (!options) return PS1X_ERROR_INVALID_ARGUMENT;
  ps1x::CompileOptions& o = options->options;
  switch (option) {
    case PS1X_OPTION_STRICT:
      o.strict = on != 0;
      return PS1X_OK;
    case PS1X_OPTION_EMIT_GLSL:
      o.emit_glsl = on != 0;
      return PS1X_OK;
    case PS1X_OPTION_EMIT_SPIRV:
      o.emit_spirv = on != 0;
      return PS1X_OK;
    case PS1X_OPTION_VALIDATE_SPIRV:
      o.validate_spirv = on != 0;
      return PS1X_OK;
    case PS1X_OPTION_SKIP_VALIDATION:
      o.skip_validation = on != 0;
      return PS1X_OK;
    case PS1X_OPTION_MAX_ENUM:
      break;
  }
  return PS1X_ERROR_INVALID_ARGUMENT;
}

ps1x_status ps1x_compile_options_add_define(ps1x_compile_options* options, const char* name,
                                            const char* value) {
  if (!options || !name) return PS1X_ERROR_INVALID_ARGUMENT;
  return Guarded([&] {
    options->options.defines.push_back({name, value ? value : "1"});
    return PS1X_OK;
  });
}

ps1x_status ps1x_compile_options_add_include_dir(ps1x_compile_options* options, const char* dir) {
  if (!options || !dir) return PS1X_ERROR_INVALID_ARGUMENT;
  return Guarded([&] {
    options->options.include_dirs.push_back(dir);
    return PS1X_OK;
  });
}

ps1x_status ps1x_compile_options_set_layout(ps1x_compile_options* options,
                                            const ps1x_resource_layout* layout) {
  if (!options) return PS1X_ERROR_INVALID_ARGUMENT;
  ps1x_resource_layout full = ToRecord(options->options.layout);
  if (!Receive(layout, &full) || int(full.output) < PS1X_OUTPUT_UNORM8 ||
      int(full.output) > PS1X_OUTPUT_NONE)
    return PS1X_ERROR_INVALID_ARGUMENT;
  options->options.layout = FromRecord(full);
  return PS1X_OK;
}

ps1x_status ps1x_compile_options_get_layout(const ps1x_compile_options* options,
                                            ps1x_resource_layout* out) {
  if (!options) return PS1X_ERROR_INVALID_ARGUMENT;
  return Deliver(ToRecord(options->options.layout), out);
}

// ---------------------------------------------------------------------------------------------
// Compiling

ps1x_compile_result* ps1x_compile(const char* source, size_t size, const char* file_name,
                                  const ps1x_compile_options* options) {
  if (!source) return nullptr;
  if (size == PS1X_NUL_TERMINATED) size = std::strlen(source);
  return Wrap(ps1x::Compile(std::string_view(source, size), file_name ? file_name : "<source>",
                            OptionsOf(options)));
}

ps1x_compile_result* ps1x_compile_bytecode(const uint32_t* tokens, size_t count,
                                           const char* file_name,
                                           const ps1x_compile_options* options) {
  if (!tokens && count != 0) return nullptr;
  return Wrap(ps1x::CompileBytecode(std::span<const uint32_t>(tokens, count),
                                    file_name ? file_name : "<source>", OptionsOf(options)));
}

void ps1x_compile_result_destroy(ps1x_compile_result* result) {
  delete result;
}

int ps1x_result_ok(const ps1x_compile_result* result) {
  return result && result->result.ok() ? 1 : 0;
}

int ps1x_result_version_code(const ps1x_compile_result* result) {
  return result ? result->result.version_code : 0;
}

size_t ps1x_result_error_count(const ps1x_compile_result* result) {
  return result ? result->result.errors : 0;
}

size_t ps1x_result_warning_count(const ps1x_compile_result* result) {
  return result ? result->result.warnings : 0;
}

// ---------------------------------------------------------------------------------------------
// Diagnostics

const char* ps1x_result_diagnostics(const ps1x_compile_result* result) {
  return result ? result->result.diagnostics.c_str() : "";
}

size_t ps1x_result_message_count(const ps1x_compile_result* result) {
  return result ? result->result.messages.size() : 0;
}

ps1x_status ps1x_result_message(const ps1x_compile_result* result, size_t index,
                                ps1x_message* out) {
  if (!result || index >= result->result.messages.size()) return PS1X_ERROR_INVALID_ARGUMENT;
  return Deliver(ToRecord(result->result.messages[index]), out);
}

ps1x_status ps1x_result_message_note(const ps1x_compile_result* result, size_t index, size_t note,
                                     ps1x_message* out) {
  if (!result || index >= result->result.messages.size() ||
      note >= result->result.messages[index].notes.size())
    return PS1X_ERROR_INVALID_ARGUMENT;
  return Deliver(ToRecord(result->result.messages[index].notes[note]), out);
}

// ---------------------------------------------------------------------------------------------
// Outputs

const char* ps1x_result_glsl(const ps1x_compile_result* result, size_t* size) {
  return result ? Text(result->result.glsl, size) : Empty(size);
}

const uint32_t* ps1x_result_spirv(const ps1x_compile_result* result, size_t* count) {
  if (!result) {
    if (count) *count = 0;
    return nullptr;
  }
  return Words(result->result.spirv, count);
}

const char* ps1x_result_ir(const ps1x_compile_result* result, size_t* size) {
  return result ? Text(result->result.ir, size) : Empty(size);
}

const uint32_t* ps1x_result_bytecode(const ps1x_compile_result* result, size_t* count) {
  if (!result) {
    if (count) *count = 0;
    return nullptr;
  }
  return Words(result->result.bytecode, count);
}

const char* ps1x_result_reflection_json(const ps1x_compile_result* result, size_t* size) {
  return HasReflection(result) ? Text(result->result.reflection_json, size) : Empty(size);
}

// ---------------------------------------------------------------------------------------------
// Reflection

ps1x_status ps1x_result_reflection(const ps1x_compile_result* result, ps1x_reflection* out) {
  if (!result || !out) return PS1X_ERROR_INVALID_ARGUMENT;
  if (!HasReflection(result)) return PS1X_ERROR_UNAVAILABLE;
  const ps1x::Reflection& r = result->result.reflection;
  ps1x_reflection full{};
  full.struct_size = sizeof(full);
  full.version_code = r.version_code;
  full.precision = r.precision.c_str();
  full.stage_count = r.stages.size();
  full.constant_count = r.constants.size();
  full.input_count = r.inputs.size();
  full.has_uniform_block = r.has_uniform_block;
  full.uniform_set = r.uniform_set;
  full.uniform_binding = r.uniform_binding;
  full.uniform_size = r.uniform_size;
  full.output_location = r.output_location;
  full.writes_depth = r.writes_depth;
  full.discards = r.discards;
  full.has_push_constants = r.has_push_constants;
  full.constants_in_push_constants = r.constants_in_push_constants;
  full.bump_in_push_constants = r.bump_in_push_constants;
  full.push_constant_offset = r.push_constant_offset;
  full.push_constant_size = r.push_constant_size;
  full.output = ps1x_output_conversion(r.output);
  return Deliver(full, out);
}

ps1x_status ps1x_result_stage(const ps1x_compile_result* result, size_t index,
                              ps1x_stage_info* out) {
  if (!result || !out) return PS1X_ERROR_INVALID_ARGUMENT;
  if (!HasReflection(result)) return PS1X_ERROR_UNAVAILABLE;
  const std::vector<ps1x::StageInfo>& stages = result->result.reflection.stages;
  if (index >= stages.size()) return PS1X_ERROR_INVALID_ARGUMENT;
  const ps1x::StageInfo& s = stages[index];
  ps1x_stage_info full{};
  full.struct_size = sizeof(full);
  full.stage = s.stage;
  full.sampled = s.sampled;
  full.set = s.set;
  full.binding = s.binding;
  full.type = ps1x_texture_type(s.type);
  full.projected = s.projected;
  full.bump_matrix = s.bump_matrix;
  full.bump_luminance = s.bump_luminance;
  full.bump_matrix_offset = s.bump_matrix_offset;
  full.bump_luminance_offset = s.bump_luminance_offset;
  return Deliver(full, out);
}

ps1x_status ps1x_result_constant(const ps1x_compile_result* result, size_t index,
                                 ps1x_constant_info* out) {
  if (!result || !out) return PS1X_ERROR_INVALID_ARGUMENT;
  if (!HasReflection(result)) return PS1X_ERROR_UNAVAILABLE;
  const std::vector<ps1x::ConstantInfo>& constants = result->result.reflection.constants;
  if (index >= constants.size()) return PS1X_ERROR_INVALID_ARGUMENT;
  ps1x_constant_info full{};
  full.struct_size = sizeof(full);
  full.index = constants[index].index;
  full.offset = constants[index].offset;
  return Deliver(full, out);
}

ps1x_status ps1x_result_input(const ps1x_compile_result* result, size_t index,
                              ps1x_input_info* out) {
  if (!result || !out) return PS1X_ERROR_INVALID_ARGUMENT;
  if (!HasReflection(result)) return PS1X_ERROR_UNAVAILABLE;
  const std::vector<ps1x::InputInfo>& inputs = result->result.reflection.inputs;
  if (index >= inputs.size()) return PS1X_ERROR_INVALID_ARGUMENT;
  const ps1x::InputInfo& i = inputs[index];
  ps1x_input_info full{};
  full.struct_size = sizeof(full);
  full.kind = i.kind == ps1x::InputInfo::Kind::kColor ? PS1X_INPUT_COLOR : PS1X_INPUT_TEXCOORD;
  full.index = i.index;
  full.name = i.name.c_str();
  full.location = i.location;
  full.components = i.components;
  full.read_mask = i.read_mask;
  full.flat = i.flat;
  return Deliver(full, out);
}

// ---------------------------------------------------------------------------------------------
// The vertex side

ps1x_vertex_shader* ps1x_vertex_shader_create(const ps1x_compile_result* fragment,
                                              const ps1x_vertex_outputs* outputs,
                                              const ps1x_compile_options* options) {
  if (!HasReflection(fragment)) return nullptr;
  const ps1x::VertexOutputs defaults;
  ps1x_vertex_outputs full{};
  full.struct_size = sizeof(full);
  full.diffuse = defaults.diffuse;
  full.specular = defaults.specular;
  full.flat_shading = defaults.flat_shading;
  if (outputs && !Receive(outputs, &full)) return nullptr;
  ps1x::VertexOutputs o;
  o.diffuse = full.diffuse != 0;
  o.specular = full.specular != 0;
  o.flat_shading = full.flat_shading != 0;
  for (size_t k = 0; k < o.texcoord_components.size(); ++k)  // a count above 4 stays one
    o.texcoord_components[k] = uint8_t(std::min<uint32_t>(full.texcoord_components[k], 255));
  ps1x::VertexShaderOptions vo;
  vo.emit_spirv = OptionsOf(options).emit_spirv;
  vo.validate_spirv = OptionsOf(options).validate_spirv;
  ps1x::VertexInterface v = ps1x::MakePassThroughVertexShader(fragment->result.reflection, o, vo);
  return new (std::nothrow) ps1x_vertex_shader{std::move(v)};
}

void ps1x_vertex_shader_destroy(ps1x_vertex_shader* shader) {
  delete shader;
}

int ps1x_vertex_shader_ok(const ps1x_vertex_shader* shader) {
  return shader && shader->vertex.ok() ? 1 : 0;
}

const char* ps1x_vertex_shader_error_code(const ps1x_vertex_shader* shader) {
  return shader ? shader->vertex.code.c_str() : "";
}

const char* ps1x_vertex_shader_error(const ps1x_vertex_shader* shader) {
  return shader ? shader->vertex.error.c_str() : "";
}

const char* ps1x_vertex_shader_glsl(const ps1x_vertex_shader* shader, size_t* size) {
  return shader ? Text(shader->vertex.glsl, size) : Empty(size);
}

const uint32_t* ps1x_vertex_shader_spirv(const ps1x_vertex_shader* shader, size_t* count) {
  if (!shader) {
    if (count) *count = 0;
    return nullptr;
  }
  return Words(shader->vertex.spirv, count);
}

size_t ps1x_vertex_shader_attribute_count(const ps1x_vertex_shader* shader) {
  return shader ? shader->vertex.attributes.size() : 0;
}

ps1x_status ps1x_vertex_shader_attribute(const ps1x_vertex_shader* shader, size_t index,
                                         ps1x_vertex_attribute* out) {
  if (!shader || index >= shader->vertex.attributes.size()) return PS1X_ERROR_INVALID_ARGUMENT;
  const ps1x::VertexAttribute& a = shader->vertex.attributes[index];
  ps1x_vertex_attribute full{};
  full.struct_size = sizeof(full);
  full.name = a.name.c_str();
  full.location = a.location;
  full.components = a.components;
  return Deliver(full, out);
}

size_t ps1x_vertex_shader_varying_count(const ps1x_vertex_shader* shader) {
  return shader ? shader->vertex.varyings.size() : 0;
}

ps1x_status ps1x_vertex_shader_varying(const ps1x_vertex_shader* shader, size_t index,
                                       ps1x_vertex_varying* out) {
  if (!shader || index >= shader->vertex.varyings.size()) return PS1X_ERROR_INVALID_ARGUMENT;
  const ps1x::VertexVarying& v = shader->vertex.varyings[index];
  ps1x_vertex_varying full{};
  full.struct_size = sizeof(full);
  full.name = v.name.c_str();
  full.location = v.location;
  full.components = v.components;
  full.flat = v.flat;
  full.attribute = v.attribute;
  for (size_t c = 0; c < 4; ++c) full.value[c] = v.value[c];
  return Deliver(full, out);
}

}  // extern "C"
