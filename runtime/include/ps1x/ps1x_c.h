/* ps1x C API: compile Direct3D 8 pixel shaders (ps.1.0 - ps.1.4) to GLSL 450 and SPIR-V with
 * reflection, from C or any language with a C foreign-function interface. A C99 header over
 * the C++ API of <ps1x/ps1x.h>, with a stable ABI:
 *
 *   - Options and results are opaque handles, created and destroyed by the library. Options
 *     are set through functions, so new options add functions, never fields; the resource
 *     layout, a group of fields, is set from a record (below).
 *   - The record structs (ps1x_message, ps1x_reflection, ps1x_stage_info, ...) begin with
 *     `struct_size`: set it to sizeof(the struct) before the call (the PS1X_INIT macro does),
 *     and the library writes at most that many bytes and sets it to the number it wrote (a
 *     record the caller passes in, as ps1x_resource_layout, is read up to struct_size). New
 *     fields are appended at the end, so an older program keeps working with a newer library.
 *   - Nothing throws or aborts across the boundary. Every function accepts NULL handles: an
 *     accessor then returns 0, an empty string or NULL, a setter PS1X_ERROR_INVALID_ARGUMENT.
 *   - Strings and arrays a result returns stay valid until the result is destroyed. Strings
 *     are NUL-terminated UTF-8 (the GLSL, IR and JSON texts are also returned with a size).
 *   - Every function is re-entrant; a handle may be used by one thread at a time.
 *   - Each enum ends with a *_MAX_ENUM value that only gives it the size and range of a
 *     32-bit int (any int a caller passes is a value of its type); it names no option.
 *
 *   ps1x_compile_options* o = ps1x_compile_options_create();
 *   ps1x_compile_options_set_precision(o, "fixed8");
 *   ps1x_compile_result* r = ps1x_compile(text, PS1X_NUL_TERMINATED, "water.psh", o);
 *   if (!ps1x_result_ok(r)) fputs(ps1x_result_diagnostics(r), stderr);
 *   size_t words = 0;
 *   const uint32_t* spirv = ps1x_result_spirv(r, &words);
 *   ps1x_compile_result_destroy(r);
 *   ps1x_compile_options_destroy(o);
 *
 * The generated shaders use the resource layout of the options (by default the fixed one that
 * <ps1x/ps1x_compile.h> describes); the reflection says which slots a shader uses, and
 * ps1x_vertex_shader_create() gives the vertex interface and a pass-through vertex shader. */
#ifndef PS1X_C_H_
#define PS1X_C_H_

#include <stddef.h>
#include <stdint.h>

#include "ps1x/ps1x_export.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------------------------- */
/* Versions */

/** The version of this header's ABI; a library supports this value and every lower one.
 * 2 added the resource layout, the push-constant and output fields of ps1x_reflection, `flat`
 * of ps1x_input_info, and the vertex shader. */
#define PS1X_C_ABI_VERSION 2

/** The library's version, "0.1.0". */
PS1X_API const char* ps1x_version_string(void);
/** The library's version as major * 10000 + minor * 100 + patch (0.1.0: 100). */
PS1X_API uint32_t ps1x_version(void);
/** The highest PS1X_C_ABI_VERSION the library supports. */
PS1X_API uint32_t ps1x_abi_version(void);

/** Sets a record's struct_size before an accessor fills it: `ps1x_message m = PS1X_INIT(m);`
 * (the other fields start at zero). */
#define PS1X_INIT(record) \
  { .struct_size = sizeof(record) }

/* ---------------------------------------------------------------------------------------- */
/* Status codes */

typedef enum ps1x_status {
  PS1X_OK = 0,
  PS1X_ERROR_INVALID_ARGUMENT = 1, /**< a NULL handle or pointer, an index out of range */
  PS1X_ERROR_OUT_OF_MEMORY = 2,
  PS1X_ERROR_UNAVAILABLE = 3, /**< the result has no such output (no reflection without GLSL) */
  PS1X_STATUS_MAX_ENUM = 0x7FFFFFFF
} ps1x_status;

/** "ok", "invalid-argument", "out-of-memory", "unavailable"; "unknown" for other values. */
PS1X_API const char* ps1x_status_name(ps1x_status status);

/* ---------------------------------------------------------------------------------------- */
/* Compile options (ps1x::CompileOptions) */

/** The dimension of the texture bound at a stage (ps.1.x declares none). */
typedef enum ps1x_texture_type {
  PS1X_TEXTURE_1D = 0,
  PS1X_TEXTURE_2D = 1,
  PS1X_TEXTURE_3D = 2,
  PS1X_TEXTURE_CUBE = 3,
  PS1X_TEXTURE_MAX_ENUM = 0x7FFFFFFF
} ps1x_texture_type;

/** The on/off options; their defaults are those of ps1x::CompileOptions. */
typedef enum ps1x_option {
  PS1X_OPTION_STRICT = 0,          /**< off: DX8.1-runtime rules as errors, not warnings */
  PS1X_OPTION_EMIT_GLSL = 1,       /**< on: produce GLSL and reflection */
  PS1X_OPTION_EMIT_SPIRV = 2,      /**< on: produce SPIR-V (needs EMIT_GLSL) */
  PS1X_OPTION_VALIDATE_SPIRV = 3,  /**< on: validate the SPIR-V (Vulkan 1.0 rules) */
  PS1X_OPTION_SKIP_VALIDATION = 4, /**< off: read without the per-version rules */
  PS1X_OPTION_MAX_ENUM = 0x7FFFFFFF
} ps1x_option;

typedef struct ps1x_compile_options ps1x_compile_options;

/** Options with every default (precision "default", 2D textures, no projection); NULL when
 * out of memory. */
PS1X_API ps1x_compile_options* ps1x_compile_options_create(void);
PS1X_API void ps1x_compile_options_destroy(ps1x_compile_options* options);

/** A profile name ("float", "clamp", "fixed8", "fixed12"), "default", or a custom list such
 * as "range=8,step=1/4096,round=even". An invalid text is reported by the compile (E5001). */
PS1X_API ps1x_status ps1x_compile_options_set_precision(ps1x_compile_options* options,
                                                        const char* precision);
/** The texture type at `stage` (0..5). */
PS1X_API ps1x_status ps1x_compile_options_set_texture_type(ps1x_compile_options* options, int stage,
                                                           ps1x_texture_type type);
/** D3DTTFF_PROJECTED of `stage` (0..5): 0 = off, or the coordinate count 2, 3 or 4. Other
 * counts from 0 to 255 are reported by the compile (E5002). */
PS1X_API ps1x_status ps1x_compile_options_set_projected(ps1x_compile_options* options, int stage,
                                                        int count);
/** Turns an on/off option on (`on` non-zero) or off. */
PS1X_API ps1x_status ps1x_compile_options_set_option(ps1x_compile_options* options,
                                                     ps1x_option option, int on);
/** Adds a preprocessor macro, as `-D NAME=VALUE`; a NULL `value` defines it as "1". */
PS1X_API ps1x_status ps1x_compile_options_add_define(ps1x_compile_options* options,
                                                     const char* name, const char* value);
/** Adds a folder that `#include` searches. */
PS1X_API ps1x_status ps1x_compile_options_add_include_dir(ps1x_compile_options* options,
                                                          const char* dir);

/* ---------------------------------------------------------------------------------------- */
/* Resource layout (ps1x::ResourceLayout): where the generated shader finds its resources */

/** What the shader writes to its colour output (r0 is the pixel colour). */
typedef enum ps1x_output_conversion {
  PS1X_OUTPUT_UNORM8 = 0,   /**< Saturate(r0) rounded to the UNORM8 grid in the shader */
  PS1X_OUTPUT_SATURATE = 1, /**< Saturate(r0), rounded by the target's conversion */
  PS1X_OUTPUT_NONE = 2,     /**< r0 as the numeric model leaves it (a float target) */
  PS1X_OUTPUT_MAX_ENUM = 0x7FFFFFFF
} ps1x_output_conversion;

/** A descriptor's set and binding. */
typedef struct ps1x_descriptor_slot {
  uint32_t set;
  uint32_t binding;
} ps1x_descriptor_slot;

/** The fields of ps1x::ResourceLayout (docs/embedding.md, "Resource layout"). Read the
 * options' layout first (ps1x_compile_options_get_layout: the defaults for new options),
 * change what differs, then set it. */
typedef struct ps1x_resource_layout {
  size_t struct_size;
  ps1x_descriptor_slot textures[6]; /**< stage s; default set 0, binding s */
  ps1x_descriptor_slot uniforms;    /**< the std140 uniform block; default set 0, binding 8 */
  int push_constants;               /**< c0..c7 in fragment push constants; default 0 */
  int bump_in_push_constants;       /**< the bump data after them (320 bytes); default 0 */
  uint32_t push_constant_offset;    /**< byte offset of c0, a multiple of 16; default 0 */
  uint32_t max_push_constant_size;  /**< the device's maxPushConstantsSize; default 128 */
  uint32_t input_location_base;     /**< v0 here, v1 at + 1, t# at + 2 + #; default 0 */
  int flat_colors;                  /**< v0, v1 declared flat (D3DSHADE_FLAT); default 0 */
  ps1x_output_conversion output;    /**< default PS1X_OUTPUT_UNORM8 */
} ps1x_resource_layout;

/** Sets the layout from the first `layout->struct_size` bytes of `layout`; the fields beyond
 * them keep their values (an older program leaves the newer fields as they are). An
 * `output` that is no enumerator is PS1X_ERROR_INVALID_ARGUMENT (and nothing is set); any
 * other layout that cannot work is reported by the compile (E5007, naming the field). */
PS1X_API ps1x_status ps1x_compile_options_set_layout(ps1x_compile_options* options,
                                                     const ps1x_resource_layout* layout);
/** The options' layout, written as a record (at most out->struct_size bytes). */
PS1X_API ps1x_status ps1x_compile_options_get_layout(const ps1x_compile_options* options,
                                                     ps1x_resource_layout* out);

/* ---------------------------------------------------------------------------------------- */
/* Compiling */

typedef struct ps1x_compile_result ps1x_compile_result;

/** Pass as a size: the text is NUL-terminated. */
#define PS1X_NUL_TERMINATED ((size_t)-1)

/** Compiles ps.1.x assembly of `size` bytes (or PS1X_NUL_TERMINATED). `file_name` names it in
 * diagnostics (NULL: "<source>"); `options` may be NULL for the defaults. A compile error is
 * reported in the result (ps1x_result_ok() is 0). Returns NULL only when out of memory or
 * when `source` is NULL. */
PS1X_API ps1x_compile_result* ps1x_compile(const char* source, size_t size, const char* file_name,
                                           const ps1x_compile_options* options);
/** Compiles a Direct3D 8 pixel shader token stream of `count` 32-bit tokens (version token
 * first, end token last), with the same outputs as text. Malformed streams get E6xxx
 * diagnostics located by byte offset (ps1x_message.stream_offset). NULL only when out of
 * memory or when `tokens` is NULL and `count` is not 0. */
PS1X_API ps1x_compile_result* ps1x_compile_bytecode(const uint32_t* tokens, size_t count,
                                                    const char* file_name,
                                                    const ps1x_compile_options* options);
PS1X_API void ps1x_compile_result_destroy(ps1x_compile_result* result);

/** 1 when the shader compiled (warnings allowed), else 0. */
PS1X_API int ps1x_result_ok(const ps1x_compile_result* result);
/** 10..14 (major * 10 + minor) once the version was read, also for a failed compile; else 0. */
PS1X_API int ps1x_result_version_code(const ps1x_compile_result* result);
PS1X_API size_t ps1x_result_error_count(const ps1x_compile_result* result);
PS1X_API size_t ps1x_result_warning_count(const ps1x_compile_result* result);

/* ---------------------------------------------------------------------------------------- */
/* Diagnostics */

typedef enum ps1x_severity {
  PS1X_SEVERITY_ERROR = 0,
  PS1X_SEVERITY_WARNING = 1,
  PS1X_SEVERITY_NOTE = 2,
  PS1X_SEVERITY_MAX_ENUM = 0x7FFFFFFF
} ps1x_severity;

/** One diagnostic (ps1x::Message). */
typedef struct ps1x_message {
  size_t struct_size;
  ps1x_severity severity;
  const char* code; /**< "E1007", "W2301"; "" for a note */
  const char* file; /**< the file name given to the compile, or the #include file */
  uint32_t line;    /**< 1-based */
  uint32_t column;  /**< 1-based, counting bytes */
  uint32_t begin;   /**< byte range [begin, end) of the file's text */
  uint32_t end;
  const char* text;      /**< lower-case, one sentence, no final period */
  int64_t stream_offset; /**< token-stream input: byte offset of the token; else -1 */
  size_t note_count;     /**< further locations: ps1x_result_message_note */
} ps1x_message;

/** The formatted diagnostics, "FILE:LINE:COL: error: ... [E1234]" with source lines and
 * carets; "" when there are none. */
PS1X_API const char* ps1x_result_diagnostics(const ps1x_compile_result* result);
/** Errors, warnings (not their notes), in source order. */
PS1X_API size_t ps1x_result_message_count(const ps1x_compile_result* result);
PS1X_API ps1x_status ps1x_result_message(const ps1x_compile_result* result, size_t index,
                                         ps1x_message* out);
/** Note `note` of message `index` (severity PS1X_SEVERITY_NOTE, note_count 0). */
PS1X_API ps1x_status ps1x_result_message_note(const ps1x_compile_result* result, size_t index,
                                              size_t note, ps1x_message* out);

/* ---------------------------------------------------------------------------------------- */
/* Outputs */

/** GLSL 450 for Vulkan; "" (size 0) without emit_glsl or after an error. `size` may be NULL. */
PS1X_API const char* ps1x_result_glsl(const ps1x_compile_result* result, size_t* size);
/** SPIR-V 1.0 words (the first is 0x07230203); NULL (count 0) when none were produced. */
PS1X_API const uint32_t* ps1x_result_spirv(const ps1x_compile_result* result, size_t* count);
/** The canonical ps.1.x text of the program; "" after an error. */
PS1X_API const char* ps1x_result_ir(const ps1x_compile_result* result, size_t* size);
/** The program's Direct3D 8 token stream as Microsoft's assembler writes it; NULL when none. */
PS1X_API const uint32_t* ps1x_result_bytecode(const ps1x_compile_result* result, size_t* count);
/** The reflection in the `ps1x compile --reflect` JSON format; "" without reflection. */
PS1X_API const char* ps1x_result_reflection_json(const ps1x_compile_result* result, size_t* size);

/* ---------------------------------------------------------------------------------------- */
/* Reflection (ps1x::Reflection): what the generated shader reads and where it is bound */

typedef struct ps1x_reflection {
  size_t struct_size;
  int version_code;      /**< 10..14 */
  const char* precision; /**< the profile's canonical text */
  size_t stage_count;    /**< ps1x_result_stage(0 .. stage_count - 1) */
  size_t constant_count; /**< ps1x_result_constant */
  size_t input_count;    /**< ps1x_result_input */
  int has_uniform_block;
  uint32_t uniform_set;
  uint32_t uniform_binding;
  uint32_t uniform_size; /**< 0, 128 (constants only), 320 (with bump data), 192 (bump only) */
  uint32_t output_location;
  int writes_depth; /**< gl_FragDepth (texdepth, texm3x2depth) */
  int discards;     /**< texkill */
  /* ABI 2: the push-constant range the shader declares (a VkPushConstantRange of the
   * fragment stage must cover [push_constant_offset, + push_constant_size)), and the output. */
  int has_push_constants;
  int constants_in_push_constants; /**< ps1x_constant_info.offset is a push-constant offset */
  int bump_in_push_constants;      /**< so are the ps1x_stage_info bump offsets */
  uint32_t push_constant_offset;
  uint32_t push_constant_size; /**< 128, or 320 with the bump data */
  ps1x_output_conversion output;
} ps1x_reflection;

/** One texture stage the shader uses: sampled, or only reading bump-environment data. */
typedef struct ps1x_stage_info {
  size_t struct_size;
  int stage;
  int sampled; /**< a combined image sampler is declared at (set, binding) */
  uint32_t set;
  uint32_t binding;
  ps1x_texture_type type;
  uint32_t projected;
  int bump_matrix;                /**< reads BUMPENVMAT (texbem, texbeml, bem) */
  int bump_luminance;             /**< reads BUMPENVLSCALE / LOFFSET (texbeml) */
  uint32_t bump_matrix_offset;    /**< byte offset in the uniform block (or push constants) */
  uint32_t bump_luminance_offset; /**< byte offset in the uniform block (or push constants) */
} ps1x_stage_info;

/** One API constant c# the shader reads. */
typedef struct ps1x_constant_info {
  size_t struct_size;
  int index;
  uint32_t offset; /**< byte offset in the uniform block, or in the push-constant range */
} ps1x_constant_info;

typedef enum ps1x_input_kind {
  PS1X_INPUT_COLOR = 0,
  PS1X_INPUT_TEXCOORD = 1,
  PS1X_INPUT_MAX_ENUM = 0x7FFFFFFF
} ps1x_input_kind;

/** One interpolated input. */
typedef struct ps1x_input_info {
  size_t struct_size;
  ps1x_input_kind kind;
  int index;        /**< v0/v1: 0/1; t#: # */
  const char* name; /**< "v0", "t3" */
  uint32_t location;
  uint32_t components; /**< declared width (4) */
  uint32_t read_mask;  /**< components actually read (bit 0 = x) */
  int flat;            /**< ABI 2: declared `flat` (v0, v1 with flat_colors) */
} ps1x_input_info;

/** PS1X_ERROR_UNAVAILABLE when the compile produced no GLSL (an error, or emit_glsl off). */
PS1X_API ps1x_status ps1x_result_reflection(const ps1x_compile_result* result,
                                            ps1x_reflection* out);
/** Ascending stage number. */
PS1X_API ps1x_status ps1x_result_stage(const ps1x_compile_result* result, size_t index,
                                       ps1x_stage_info* out);
/** Ascending constant index. */
PS1X_API ps1x_status ps1x_result_constant(const ps1x_compile_result* result, size_t index,
                                          ps1x_constant_info* out);
/** Ascending location. */
PS1X_API ps1x_status ps1x_result_input(const ps1x_compile_result* result, size_t index,
                                       ps1x_input_info* out);

/* ---------------------------------------------------------------------------------------- */
/* The vertex side (ps1x::MakePassThroughVertexShader) */

/** What the application's vertex stage produces, in Direct3D 8 terms (ps1x::VertexOutputs).
 * Fields beyond struct_size take the defaults: diffuse on, the rest off. */
typedef struct ps1x_vertex_outputs {
  size_t struct_size;
  int diffuse;                     /**< oD0, the source of v0 */
  int specular;                    /**< oD1, the source of v1 */
  uint32_t texcoord_components[6]; /**< set k: 0 = not produced, else 1..4 components */
  int flat_shading;                /**< D3DSHADE_FLAT (needs a shader with flat_colors) */
} ps1x_vertex_outputs;

/** One vertex attribute the vertex shader reads, at a fixed location: position 0, diffuse 1,
 * specular 2, texcoord k at 3 + k. */
typedef struct ps1x_vertex_attribute {
  size_t struct_size;
  const char* name; /**< "position", "diffuse", "specular", "texcoord0" .. "texcoord5" */
  uint32_t location;
  uint32_t components; /**< 1..4 floats (any format of that many components) */
} ps1x_vertex_attribute;

/** One fragment-shader input as the vertex shader writes it. */
typedef struct ps1x_vertex_varying {
  size_t struct_size;
  const char* name;    /**< "v0", "t3" (ps1x_input_info.name) */
  uint32_t location;   /**< the fragment input's location */
  uint32_t components; /**< 4 */
  int flat;
  int attribute;  /**< index of its ps1x_vertex_attribute, or -1: the constant `value` */
  float value[4]; /**< Direct3D's default when attribute is -1, else 0 */
} ps1x_vertex_varying;

typedef struct ps1x_vertex_shader ps1x_vertex_shader;

/** The vertex interface of the shader `fragment` compiled (its reflection) for `outputs` (NULL:
 * the defaults), with a GLSL 450 / SPIR-V pass-through vertex shader. Of `options` (NULL: the
 * defaults) only PS1X_OPTION_EMIT_SPIRV and PS1X_OPTION_VALIDATE_SPIRV are used. Outputs that do
 * not fit the shader give a handle whose ps1x_vertex_shader_ok() is 0 (E5008; E5005 when
 * out of memory on the way). Returns NULL
 * when `fragment` has no reflection (ps1x_result_reflection fails), when outputs->struct_size
 * is smaller than a size_t, or when out of memory. */
PS1X_API ps1x_vertex_shader* ps1x_vertex_shader_create(const ps1x_compile_result* fragment,
                                                       const ps1x_vertex_outputs* outputs,
                                                       const ps1x_compile_options* options);
PS1X_API void ps1x_vertex_shader_destroy(ps1x_vertex_shader* shader);

/** 1 when the outputs fit the fragment shader, else 0. */
PS1X_API int ps1x_vertex_shader_ok(const ps1x_vertex_shader* shader);
/** The code ("E5008") and one sentence when not ok; "" otherwise. */
PS1X_API const char* ps1x_vertex_shader_error_code(const ps1x_vertex_shader* shader);
PS1X_API const char* ps1x_vertex_shader_error(const ps1x_vertex_shader* shader);
/** The GLSL 450 vertex shader (entry point main); "" when not ok. `size` may be NULL. */
PS1X_API const char* ps1x_vertex_shader_glsl(const ps1x_vertex_shader* shader, size_t* size);
/** Its SPIR-V 1.0 words; NULL (count 0) when none were produced. */
PS1X_API const uint32_t* ps1x_vertex_shader_spirv(const ps1x_vertex_shader* shader, size_t* count);
/** The attributes the pipeline must provide, ascending location, position first. */
PS1X_API size_t ps1x_vertex_shader_attribute_count(const ps1x_vertex_shader* shader);
PS1X_API ps1x_status ps1x_vertex_shader_attribute(const ps1x_vertex_shader* shader, size_t index,
                                                  ps1x_vertex_attribute* out);
/** The outputs, one per fragment input, ascending location. */
PS1X_API size_t ps1x_vertex_shader_varying_count(const ps1x_vertex_shader* shader);
PS1X_API ps1x_status ps1x_vertex_shader_varying(const ps1x_vertex_shader* shader, size_t index,
                                                ps1x_vertex_varying* out);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* PS1X_C_H_ */
