/* The C API of <ps1x/ps1x_c.h>, compiled as C99: compiling text and token streams, the
 * reflection of a valid shader, the diagnostics of invalid ones, record versioning through
 * struct_size, and NULL handles. Expected values are derived by hand from the ps.1.x rules,
 * the token encoding (docs/bytecode.md), the fixed binding layout and the rules of
 * ResourceLayout and of the pass-through vertex shader (docs/embedding.md).
 * Prints "c_api_test: N failures" and exits non-zero when a check fails. */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "ps1x/ps1x_c.h"

static int failures = 0;

#define CHECK(cond)                                                            \
  do {                                                                         \
    if (!(cond)) {                                                             \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                              \
    }                                                                          \
  } while (0)

static int starts_with(const char* s, const char* prefix) {
  return s != NULL && strncmp(s, prefix, strlen(prefix)) == 0;
}

static void test_version(void) {
  CHECK(strcmp(ps1x_version_string(), "0.1.0") == 0);
  CHECK(ps1x_version() == 100); /* 0 * 10000 + 1 * 100 + 0 */
  CHECK(ps1x_abi_version() >= PS1X_C_ABI_VERSION);
  CHECK(PS1X_C_ABI_VERSION == 2); /* 2: the layout, push constants and the vertex shader */
  CHECK(strcmp(ps1x_status_name(PS1X_ERROR_UNAVAILABLE), "unavailable") == 0);
}

/* tex t0 from a cube map, times c2, in fixed8. */
static void test_valid_shader(void) {
  ps1x_compile_options* o = ps1x_compile_options_create();
  CHECK(o != NULL);
  CHECK(ps1x_compile_options_set_precision(o, "fixed8") == PS1X_OK);
  CHECK(ps1x_compile_options_set_texture_type(o, 0, PS1X_TEXTURE_CUBE) == PS1X_OK);
  const char* src = "ps.1.1\ntex t0\nmul r0, t0, c2\n";
  ps1x_compile_result* r = ps1x_compile(src, PS1X_NUL_TERMINATED, "cube.psh", o);
  ps1x_compile_options_destroy(o);
  CHECK(r != NULL);
  CHECK(ps1x_result_ok(r) == 1);
  CHECK(ps1x_result_error_count(r) == 0);
  CHECK(ps1x_result_version_code(r) == 11);
  CHECK(ps1x_result_message_count(r) == 0);
  CHECK(strcmp(ps1x_result_diagnostics(r), "") == 0);

  size_t words = 0;
  const uint32_t* spirv = ps1x_result_spirv(r, &words);
  CHECK(spirv != NULL && words > 5);
  if (spirv) CHECK(spirv[0] == 0x07230203u); /* the SPIR-V magic number */
  size_t glsl_size = 0;
  const char* glsl = ps1x_result_glsl(r, &glsl_size);
  CHECK(starts_with(glsl, "#version 450"));
  CHECK(glsl_size == strlen(glsl));
  CHECK(strstr(glsl, "samplerCube") != NULL);
  CHECK(strstr(ps1x_result_reflection_json(r, NULL), "\"cube\"") != NULL);

  ps1x_reflection refl = PS1X_INIT(refl);
  CHECK(ps1x_result_reflection(r, &refl) == PS1X_OK);
  CHECK(refl.struct_size == sizeof(refl));
  CHECK(refl.version_code == 11);
  CHECK(strcmp(refl.precision, "fixed8") == 0);
  CHECK(refl.stage_count == 1 && refl.constant_count == 1 && refl.input_count == 1);
  CHECK(refl.has_uniform_block == 1);
  CHECK(refl.uniform_set == 0 && refl.uniform_binding == 8);
  CHECK(refl.uniform_size == 128); /* constants only: c0..c7, 16 bytes each */
  CHECK(refl.output_location == 0 && refl.writes_depth == 0 && refl.discards == 0);

  ps1x_stage_info stage = PS1X_INIT(stage);
  CHECK(ps1x_result_stage(r, 0, &stage) == PS1X_OK);
  CHECK(stage.stage == 0 && stage.sampled == 1 && stage.set == 0 && stage.binding == 0);
  CHECK(stage.type == PS1X_TEXTURE_CUBE && stage.projected == 0 && stage.bump_matrix == 0);
  CHECK(ps1x_result_stage(r, 1, &stage) == PS1X_ERROR_INVALID_ARGUMENT);

  ps1x_constant_info c = PS1X_INIT(c);
  CHECK(ps1x_result_constant(r, 0, &c) == PS1X_OK);
  CHECK(c.index == 2 && c.offset == 32); /* c2 at 16 * 2 */

  ps1x_input_info in = PS1X_INIT(in);
  CHECK(ps1x_result_input(r, 0, &in) == PS1X_OK);
  CHECK(in.kind == PS1X_INPUT_TEXCOORD && in.index == 0 && strcmp(in.name, "t0") == 0);
  CHECK(in.location == 2); /* t# at 2 + # */
  CHECK(in.components == 4);
  CHECK(in.read_mask == 0x7); /* a cube map reads x, y, z of its coordinate */
  ps1x_compile_result_destroy(r);
}

/* An unknown mnemonic on line 3, column 3: E1007. */
static void test_invalid_shader(void) {
  const char* src = "ps.1.1\ntex t0\n  frob r0, t0\n";
  ps1x_compile_result* r = ps1x_compile(src, strlen(src), "bad.psh", NULL);
  CHECK(r != NULL);
  CHECK(ps1x_result_ok(r) == 0);
  CHECK(ps1x_result_error_count(r) == 1);
  CHECK(ps1x_result_version_code(r) == 11); /* read before the error */
  CHECK(ps1x_result_message_count(r) == 1);
  ps1x_message m = PS1X_INIT(m);
  CHECK(ps1x_result_message(r, 0, &m) == PS1X_OK);
  CHECK(m.severity == PS1X_SEVERITY_ERROR);
  CHECK(strcmp(m.code, "E1007") == 0);
  CHECK(strcmp(m.file, "bad.psh") == 0);
  CHECK(m.line == 3 && m.column == 3);
  CHECK(m.begin == 16 && m.end == 20); /* "ps.1.1\n" 7 + "tex t0\n" 7 + 2 spaces; "frob" */
  CHECK(m.stream_offset == -1);
  CHECK(strstr(m.text, "frob") != NULL);
  CHECK(starts_with(ps1x_result_diagnostics(r), "bad.psh:3:3: error: "));
  CHECK(strstr(ps1x_result_diagnostics(r), "[E1007]") != NULL);
  CHECK(ps1x_result_message(r, 1, &m) == PS1X_ERROR_INVALID_ARGUMENT);
  CHECK(ps1x_result_message_note(r, 0, 0, &m) == PS1X_ERROR_INVALID_ARGUMENT);

  size_t n = 99;
  CHECK(ps1x_result_spirv(r, &n) == NULL && n == 0);
  CHECK(strcmp(ps1x_result_glsl(r, &n), "") == 0 && n == 0);
  ps1x_reflection refl = PS1X_INIT(refl);
  CHECK(ps1x_result_reflection(r, &refl) == PS1X_ERROR_UNAVAILABLE);
  ps1x_compile_result_destroy(r);
}

/* Errors of the options, located at the version line (line 2 here, after a comment). */
static void test_option_errors(void) {
  ps1x_compile_options* o = ps1x_compile_options_create();
  CHECK(ps1x_compile_options_set_precision(o, "fixed99") == PS1X_OK);
  ps1x_compile_result* r =
      ps1x_compile("; x\nps.1.4\nmov r0, c0\n", PS1X_NUL_TERMINATED, "p.psh", o);
  ps1x_message m = PS1X_INIT(m);
  CHECK(ps1x_result_ok(r) == 0);
  CHECK(ps1x_result_message(r, 0, &m) == PS1X_OK);
  CHECK(strcmp(m.code, "E5001") == 0 && m.line == 2 && m.column == 1);
  ps1x_compile_result_destroy(r);

  CHECK(ps1x_compile_options_set_precision(o, "float") == PS1X_OK);
  CHECK(ps1x_compile_options_set_projected(o, 1, 5) == PS1X_OK); /* not 0, 2, 3 or 4 */
  r = ps1x_compile("ps.1.4\nmov r0, c0\n", PS1X_NUL_TERMINATED, "p.psh", o);
  CHECK(ps1x_result_message(r, 0, &m) == PS1X_OK);
  CHECK(strcmp(m.code, "E5002") == 0 && m.line == 1 && m.column == 1);
  ps1x_compile_result_destroy(r);

  /* skip_validation with GLSL is E5003; without GLSL the program is read and has no SPIR-V. */
  CHECK(ps1x_compile_options_set_projected(o, 1, 0) == PS1X_OK);
  CHECK(ps1x_compile_options_set_option(o, PS1X_OPTION_SKIP_VALIDATION, 1) == PS1X_OK);
  r = ps1x_compile("ps.1.4\nmov r0, c0\n", PS1X_NUL_TERMINATED, "p.psh", o);
  CHECK(ps1x_result_message(r, 0, &m) == PS1X_OK);
  CHECK(strcmp(m.code, "E5003") == 0);
  ps1x_compile_result_destroy(r);
  CHECK(ps1x_compile_options_set_option(o, PS1X_OPTION_EMIT_GLSL, 0) == PS1X_OK);
  r = ps1x_compile("ps.1.4\nmov r0, c0\n", PS1X_NUL_TERMINATED, "p.psh", o);
  CHECK(ps1x_result_ok(r) == 1);
  CHECK(ps1x_result_spirv(r, NULL) == NULL);
  CHECK(strcmp(ps1x_result_ir(r, NULL), "") != 0);
  CHECK(ps1x_result_reflection(r, &(ps1x_reflection)PS1X_INIT(ps1x_reflection)) ==
        PS1X_ERROR_UNAVAILABLE);
  ps1x_compile_result_destroy(r);
  ps1x_compile_options_destroy(o);
}

/* A macro from the options selects the constant. */
static void test_defines(void) {
  ps1x_compile_options* o = ps1x_compile_options_create();
  CHECK(ps1x_compile_options_add_define(o, "COLOR", "c5") == PS1X_OK);
  ps1x_compile_result* r = ps1x_compile("ps.1.1\nmov r0, COLOR\n", PS1X_NUL_TERMINATED, "d.psh", o);
  ps1x_constant_info c = PS1X_INIT(c);
  CHECK(ps1x_result_ok(r) == 1);
  CHECK(ps1x_result_constant(r, 0, &c) == PS1X_OK);
  CHECK(c.index == 5 && c.offset == 80);
  ps1x_compile_result_destroy(r);
  ps1x_compile_options_destroy(o);
}

/* mov r0, v0 in ps.1.1, encoded by hand: version 0xFFFF0101, mov (opcode 1), destination r0
 * with a full write mask (bit 31 | mask 0xF << 16 | type 0), source v0 with the identity
 * swizzle (bit 31 | type 1 << 28 | 0xE4 << 16), end token. */
static void test_bytecode(void) {
  static const uint32_t tokens[] = {0xFFFF0101u, 0x00000001u, 0x800F0000u, 0x90E40000u,
                                    0x0000FFFFu};
  ps1x_compile_result* text =
      ps1x_compile("ps.1.1\nmov r0, v0\n", PS1X_NUL_TERMINATED, "mov.psh", NULL);
  size_t count = 0;
  const uint32_t* written = ps1x_result_bytecode(text, &count);
  CHECK(count == 5 && written != NULL);
  if (written && count == 5) CHECK(memcmp(written, tokens, sizeof(tokens)) == 0);
  ps1x_compile_result_destroy(text);

  ps1x_compile_result* r = ps1x_compile_bytecode(tokens, 5, "mov.pso", NULL);
  CHECK(ps1x_result_ok(r) == 1);
  const uint32_t* spirv = ps1x_result_spirv(r, &count);
  CHECK(spirv != NULL && spirv[0] == 0x07230203u);
  ps1x_input_info in = PS1X_INIT(in);
  CHECK(ps1x_result_input(r, 0, &in) == PS1X_OK);
  CHECK(in.kind == PS1X_INPUT_COLOR && in.location == 0);
  ps1x_compile_result_destroy(r);

  /* rcp (opcode 6) is no ps.1.x instruction: E6006 at the token after the version, byte 4. */
  static const uint32_t bad[] = {0xFFFF0101u, 0x00000006u, 0x0000FFFFu};
  r = ps1x_compile_bytecode(bad, 3, "bad.pso", NULL);
  ps1x_message m = PS1X_INIT(m);
  CHECK(ps1x_result_ok(r) == 0);
  CHECK(ps1x_result_message(r, 0, &m) == PS1X_OK);
  CHECK(strcmp(m.code, "E6006") == 0 && m.stream_offset == 4);
  ps1x_compile_result_destroy(r);
}

/* A record from an older header (only struct_size and severity) gets only those bytes. */
static void test_struct_size(void) {
  ps1x_compile_result* r = ps1x_compile("ps.1.1\nfrob\n", PS1X_NUL_TERMINATED, "s.psh", NULL);
  ps1x_message m;
  memset(&m, 0, sizeof(m));
  m.struct_size = offsetof(ps1x_message, severity) + sizeof(m.severity);
  m.severity = PS1X_SEVERITY_NOTE;
  m.line = 12345;
  CHECK(ps1x_result_message(r, 0, &m) == PS1X_OK);
  CHECK(m.struct_size == offsetof(ps1x_message, severity) + sizeof(m.severity));
  CHECK(m.severity == PS1X_SEVERITY_ERROR);
  CHECK(m.line == 12345 && m.code == NULL); /* not written */
  m.struct_size = 1;                        /* too small for struct_size itself */
  CHECK(ps1x_result_message(r, 0, &m) == PS1X_ERROR_INVALID_ARGUMENT);
  CHECK(ps1x_result_message(r, 0, NULL) == PS1X_ERROR_INVALID_ARGUMENT);
  ps1x_compile_result_destroy(r);
}

/* The default layout as ps1x_compile.h gives it: stage s at set 0 binding s, the uniform
 * block at set 0 binding 8, 128 push-constant bytes allowed, everything else off or 0. */
static void test_default_layout(void) {
  ps1x_compile_options* o = ps1x_compile_options_create();
  ps1x_resource_layout l = PS1X_INIT(l);
  CHECK(ps1x_compile_options_get_layout(o, &l) == PS1X_OK);
  CHECK(l.struct_size == sizeof(l));
  for (uint32_t s = 0; s < 6; ++s) CHECK(l.textures[s].set == 0 && l.textures[s].binding == s);
  CHECK(l.uniforms.set == 0 && l.uniforms.binding == 8);
  CHECK(l.push_constants == 0 && l.bump_in_push_constants == 0);
  CHECK(l.push_constant_offset == 0 && l.max_push_constant_size == 128);
  CHECK(l.input_location_base == 0 && l.flat_colors == 0);
  CHECK(l.output == PS1X_OUTPUT_UNORM8);

  /* The default layout's reflection: no push constants, the rounded output. */
  ps1x_compile_result* r = ps1x_compile("ps.1.1\nmov r0, c1\n", PS1X_NUL_TERMINATED, "d.psh", o);
  ps1x_reflection refl = PS1X_INIT(refl);
  CHECK(ps1x_result_reflection(r, &refl) == PS1X_OK);
  CHECK(refl.has_push_constants == 0 && refl.constants_in_push_constants == 0);
  CHECK(refl.push_constant_size == 0 && refl.output == PS1X_OUTPUT_UNORM8);
  CHECK(refl.has_uniform_block == 1 && refl.uniform_binding == 8);
  ps1x_compile_result_destroy(r);
  ps1x_compile_options_destroy(o);
}

/* The layout the examples use: textures in set 1 from binding 3, c0-c7 in push constants at
 * offset 0, v0 at location 4, flat colours, the unrounded output. */
static ps1x_compile_options* layout_options(void) {
  ps1x_compile_options* o = ps1x_compile_options_create();
  ps1x_resource_layout l = PS1X_INIT(l);
  CHECK(ps1x_compile_options_get_layout(o, &l) == PS1X_OK);
  for (uint32_t s = 0; s < 6; ++s) l.textures[s] = (ps1x_descriptor_slot){1, 3 + s};
  l.uniforms = (ps1x_descriptor_slot){2, 0};
  l.push_constants = 1;
  l.input_location_base = 4;
  l.flat_colors = 1;
  l.output = PS1X_OUTPUT_SATURATE;
  CHECK(ps1x_compile_options_set_layout(o, &l) == PS1X_OK);
  return o;
}

static void test_layout(void) {
  ps1x_compile_options* o = layout_options();
  ps1x_resource_layout back = PS1X_INIT(back);
  CHECK(ps1x_compile_options_get_layout(o, &back) == PS1X_OK);
  CHECK(back.textures[5].set == 1 && back.textures[5].binding == 8);
  CHECK(back.push_constants == 1 && back.input_location_base == 4 && back.flat_colors == 1);
  CHECK(back.output == PS1X_OUTPUT_SATURATE);

  const char* src = "ps.1.1\ntex t0\nmul r0, t0, c2\nadd r0, r0, v0\n";
  ps1x_compile_result* r = ps1x_compile(src, PS1X_NUL_TERMINATED, "l.psh", o);
  CHECK(ps1x_result_ok(r) == 1);
  ps1x_reflection refl = PS1X_INIT(refl);
  CHECK(ps1x_result_reflection(r, &refl) == PS1X_OK);
  CHECK(refl.struct_size == sizeof(refl));
  CHECK(refl.has_push_constants == 1 && refl.constants_in_push_constants == 1);
  CHECK(refl.bump_in_push_constants == 0);
  CHECK(refl.push_constant_offset == 0 && refl.push_constant_size == 128); /* c0..c7 */
  CHECK(refl.has_uniform_block == 0 && refl.uniform_size == 0);            /* no bump data */
  CHECK(refl.output == PS1X_OUTPUT_SATURATE);
  ps1x_stage_info stage = PS1X_INIT(stage);
  CHECK(ps1x_result_stage(r, 0, &stage) == PS1X_OK);
  CHECK(stage.sampled == 1 && stage.set == 1 && stage.binding == 3);
  ps1x_constant_info c = PS1X_INIT(c);
  CHECK(ps1x_result_constant(r, 0, &c) == PS1X_OK);
  CHECK(c.index == 2 && c.offset == 32); /* 0 + 16 * 2 in the push-constant range */
  ps1x_input_info in = PS1X_INIT(in);
  CHECK(ps1x_result_input(r, 0, &in) == PS1X_OK);
  CHECK(strcmp(in.name, "v0") == 0 && in.location == 4 && in.flat == 1);
  CHECK(ps1x_result_input(r, 1, &in) == PS1X_OK);
  CHECK(strcmp(in.name, "t0") == 0 && in.location == 6 && in.flat == 0); /* 4 + 2 + 0 */
  CHECK(strstr(ps1x_result_glsl(r, NULL), "push_constant") != NULL);
  ps1x_compile_result_destroy(r);

  /* An offset moves the range and every constant: c2 at 64 + 32 = 96, bytes [64, 192). */
  back.push_constant_offset = 64;
  back.max_push_constant_size = 256;
  CHECK(ps1x_compile_options_set_layout(o, &back) == PS1X_OK);
  r = ps1x_compile(src, PS1X_NUL_TERMINATED, "l.psh", o);
  CHECK(ps1x_result_reflection(r, &refl) == PS1X_OK);
  CHECK(refl.push_constant_offset == 64 && refl.push_constant_size == 128);
  CHECK(ps1x_result_constant(r, 0, &c) == PS1X_OK && c.offset == 96);
  ps1x_compile_result_destroy(r);

  /* 64 + 128 bytes do not fit in 128: E5007 at the version line. */
  back.max_push_constant_size = 128;
  CHECK(ps1x_compile_options_set_layout(o, &back) == PS1X_OK);
  r = ps1x_compile(src, PS1X_NUL_TERMINATED, "l.psh", o);
  ps1x_message m = PS1X_INIT(m);
  CHECK(ps1x_result_ok(r) == 0);
  CHECK(ps1x_result_message(r, 0, &m) == PS1X_OK);
  CHECK(strcmp(m.code, "E5007") == 0 && m.line == 1 && m.column == 1);
  CHECK(strstr(m.text, "max_push_constant_size") != NULL);
  ps1x_compile_result_destroy(r);

  /* Two stages in one slot: E5007, whatever the shader uses. */
  back.push_constant_offset = 0;
  back.textures[4] = back.textures[1];
  CHECK(ps1x_compile_options_set_layout(o, &back) == PS1X_OK);
  r = ps1x_compile("ps.1.1\nmov r0, v0\n", PS1X_NUL_TERMINATED, "l.psh", o);
  CHECK(ps1x_result_message(r, 0, &m) == PS1X_OK && strcmp(m.code, "E5007") == 0);
  ps1x_compile_result_destroy(r);

  /* An output that is no enumerator is refused and changes nothing. */
  ps1x_resource_layout bad = back;
  bad.output = (ps1x_output_conversion)3;
  bad.flat_colors = 0;
  CHECK(ps1x_compile_options_set_layout(o, &bad) == PS1X_ERROR_INVALID_ARGUMENT);
  bad.output = (ps1x_output_conversion)258; /* 2 if narrowed to a byte */
  CHECK(ps1x_compile_options_set_layout(o, &bad) == PS1X_ERROR_INVALID_ARGUMENT);
  CHECK(ps1x_compile_options_get_layout(o, &back) == PS1X_OK);
  CHECK(back.flat_colors == 1 && back.output == PS1X_OUTPUT_SATURATE);
  ps1x_compile_options_destroy(o);
}

/* Records of an older header: a layout of only the slots sets those and leaves the rest; a
 * reflection record without the push-constant fields gets only the bytes before them. */
static void test_layout_struct_size(void) {
  ps1x_compile_options* o = layout_options();
  ps1x_resource_layout old;
  memset(&old, 0, sizeof(old));
  old.struct_size = offsetof(ps1x_resource_layout, push_constants);
  old.textures[0] = (ps1x_descriptor_slot){3, 1};
  old.uniforms = (ps1x_descriptor_slot){3, 0};
  CHECK(ps1x_compile_options_set_layout(o, &old) == PS1X_OK);
  ps1x_resource_layout l = PS1X_INIT(l);
  CHECK(ps1x_compile_options_get_layout(o, &l) == PS1X_OK);
  CHECK(l.textures[0].set == 3 && l.textures[0].binding == 1);
  CHECK(l.textures[1].set == 0 && l.textures[1].binding == 0); /* zeroed in `old` */
  CHECK(l.push_constants == 1 && l.input_location_base == 4);  /* kept */
  old.struct_size = 1;
  CHECK(ps1x_compile_options_set_layout(o, &old) == PS1X_ERROR_INVALID_ARGUMENT);
  CHECK(ps1x_compile_options_set_layout(o, NULL) == PS1X_ERROR_INVALID_ARGUMENT);

  l.struct_size = offsetof(ps1x_resource_layout, uniforms);
  l.uniforms.binding = 77;
  CHECK(ps1x_compile_options_get_layout(o, &l) == PS1X_OK);
  CHECK(l.struct_size == offsetof(ps1x_resource_layout, uniforms) && l.uniforms.binding == 77);
  ps1x_compile_options_destroy(o);

  o = layout_options();
  ps1x_compile_result* r = ps1x_compile("ps.1.1\nmov r0, c0\n", PS1X_NUL_TERMINATED, "o.psh", o);
  ps1x_reflection refl;
  memset(&refl, 0, sizeof(refl));
  refl.struct_size = offsetof(ps1x_reflection, has_push_constants);
  refl.push_constant_size = 12345;
  CHECK(ps1x_result_reflection(r, &refl) == PS1X_OK);
  CHECK(refl.struct_size == offsetof(ps1x_reflection, has_push_constants));
  CHECK(refl.constant_count == 1 && refl.has_uniform_block == 0);
  CHECK(refl.has_push_constants == 0 && refl.push_constant_size == 12345); /* not written */
  ps1x_compile_result_destroy(r);
  ps1x_compile_options_destroy(o);
}

/* The vertex interface of the layout's shader for FVF diffuse + a 2D coordinate set, flat:
 * position at attribute 0, diffuse at 1, texcoord0 at 3 + 0 with 2 components; the outputs at
 * the fragment inputs' locations 4 (v0, flat) and 6 (t0). */
static void test_vertex_shader(void) {
  ps1x_compile_options* o = layout_options();
  ps1x_compile_result* r =
      ps1x_compile("ps.1.1\ntex t0\nadd r0, t0, v0\n", PS1X_NUL_TERMINATED, "v.psh", o);
  CHECK(ps1x_result_ok(r) == 1);
  ps1x_vertex_outputs out = PS1X_INIT(out);
  out.diffuse = 1;
  out.texcoord_components[0] = 2;
  out.flat_shading = 1;
  ps1x_vertex_shader* vs = ps1x_vertex_shader_create(r, &out, NULL);
  CHECK(vs != NULL);
  CHECK(ps1x_vertex_shader_ok(vs) == 1);
  CHECK(strcmp(ps1x_vertex_shader_error(vs), "") == 0);
  CHECK(strcmp(ps1x_vertex_shader_error_code(vs), "") == 0);
  size_t n = 0;
  const char* glsl = ps1x_vertex_shader_glsl(vs, &n);
  CHECK(starts_with(glsl, "#version 450") && n == strlen(glsl));
  CHECK(strstr(glsl, "layout(location = 3) in vec2") != NULL);
  CHECK(strstr(glsl, "layout(location = 4) flat out vec4") != NULL);
  const uint32_t* spirv = ps1x_vertex_shader_spirv(vs, &n);
  CHECK(spirv != NULL && n > 5);
  if (spirv) CHECK(spirv[0] == 0x07230203u);

  static const char* const names[] = {"position", "diffuse", "texcoord0"};
  static const uint32_t locations[] = {0, 1, 3}, components[] = {4, 4, 2};
  CHECK(ps1x_vertex_shader_attribute_count(vs) == 3);
  for (size_t i = 0; i < 3; ++i) {
    ps1x_vertex_attribute a = PS1X_INIT(a);
    CHECK(ps1x_vertex_shader_attribute(vs, i, &a) == PS1X_OK);
    CHECK(strcmp(a.name, names[i]) == 0);
    CHECK(a.location == locations[i] && a.components == components[i]);
  }
  ps1x_vertex_attribute a = PS1X_INIT(a);
  CHECK(ps1x_vertex_shader_attribute(vs, 3, &a) == PS1X_ERROR_INVALID_ARGUMENT);
  CHECK(ps1x_vertex_shader_varying_count(vs) == 2);
  ps1x_vertex_varying v = PS1X_INIT(v);
  CHECK(ps1x_vertex_shader_varying(vs, 0, &v) == PS1X_OK);
  CHECK(strcmp(v.name, "v0") == 0 && v.location == 4 && v.components == 4);
  CHECK(v.flat == 1 && v.attribute == 1);
  CHECK(ps1x_vertex_shader_varying(vs, 1, &v) == PS1X_OK);
  CHECK(strcmp(v.name, "t0") == 0 && v.location == 6 && v.flat == 0 && v.attribute == 2);
  CHECK(ps1x_vertex_shader_varying(vs, 2, &v) == PS1X_ERROR_INVALID_ARGUMENT);
  ps1x_vertex_shader_destroy(vs);

  /* Gouraud outputs for flat colours: E5008, nothing to bind. */
  out.flat_shading = 0;
  vs = ps1x_vertex_shader_create(r, &out, NULL);
  CHECK(vs != NULL && ps1x_vertex_shader_ok(vs) == 0);
  CHECK(strcmp(ps1x_vertex_shader_error_code(vs), "E5008") == 0);
  CHECK(strstr(ps1x_vertex_shader_error(vs), "flat") != NULL);
  CHECK(ps1x_vertex_shader_attribute_count(vs) == 0);
  CHECK(ps1x_vertex_shader_spirv(vs, &n) == NULL && n == 0);
  ps1x_vertex_shader_destroy(vs);

  /* 260 components is no count from 1 to 4 (it would be 4 if narrowed to a byte). */
  out.flat_shading = 1;
  out.texcoord_components[0] = 260;
  vs = ps1x_vertex_shader_create(r, &out, NULL);
  CHECK(ps1x_vertex_shader_ok(vs) == 0);
  CHECK(strcmp(ps1x_vertex_shader_error_code(vs), "E5008") == 0);
  ps1x_vertex_shader_destroy(vs);
  ps1x_compile_result_destroy(r);
  ps1x_compile_options_destroy(o);
}

/* Default outputs (diffuse only) for a shader reading v1 and t1: both get Direct3D's
 * defaults as constants, v1 (0, 0, 0, 0) and t1 (0, 0, 0, 1); only the position is read. */
static void test_vertex_defaults(void) {
  ps1x_compile_result* r =
      ps1x_compile("ps.1.1\ntex t1\nadd r0, t1, v1\n", PS1X_NUL_TERMINATED, "d.psh", NULL);
  ps1x_compile_options* o = ps1x_compile_options_create();
  CHECK(ps1x_compile_options_set_option(o, PS1X_OPTION_EMIT_SPIRV, 0) == PS1X_OK);
  ps1x_vertex_shader* vs = ps1x_vertex_shader_create(r, NULL, o);
  ps1x_compile_options_destroy(o);
  CHECK(ps1x_vertex_shader_ok(vs) == 1);
  CHECK(ps1x_vertex_shader_spirv(vs, NULL) == NULL); /* emit_spirv off */
  CHECK(strcmp(ps1x_vertex_shader_glsl(vs, NULL), "") != 0);
  CHECK(ps1x_vertex_shader_attribute_count(vs) == 1);
  ps1x_vertex_varying v = PS1X_INIT(v);
  CHECK(ps1x_vertex_shader_varying(vs, 0, &v) == PS1X_OK);
  CHECK(strcmp(v.name, "v1") == 0 && v.location == 1 && v.attribute == -1);
  CHECK(v.value[0] == 0 && v.value[1] == 0 && v.value[2] == 0 && v.value[3] == 0);
  CHECK(ps1x_vertex_shader_varying(vs, 1, &v) == PS1X_OK);
  CHECK(strcmp(v.name, "t1") == 0 && v.location == 3 && v.attribute == -1); /* 2 + 1 */
  CHECK(v.value[0] == 0 && v.value[1] == 0 && v.value[2] == 0 && v.value[3] == 1);
  ps1x_vertex_shader_destroy(vs);

  /* An older outputs record (only struct_size and diffuse): the rest are the defaults. */
  ps1x_vertex_outputs old;
  memset(&old, 0xFF, sizeof(old));
  old.struct_size = offsetof(ps1x_vertex_outputs, specular);
  old.diffuse = 1;
  vs = ps1x_vertex_shader_create(r, &old, NULL);
  CHECK(ps1x_vertex_shader_ok(vs) == 1 && ps1x_vertex_shader_attribute_count(vs) == 1);
  ps1x_vertex_shader_destroy(vs);
  old.struct_size = 1;
  CHECK(ps1x_vertex_shader_create(r, &old, NULL) == NULL);
  ps1x_compile_result_destroy(r);

  /* No reflection: a failed compile, or none at all. */
  r = ps1x_compile("ps.1.1\nfrob\n", PS1X_NUL_TERMINATED, "f.psh", NULL);
  CHECK(ps1x_vertex_shader_create(r, NULL, NULL) == NULL);
  ps1x_compile_result_destroy(r);
  CHECK(ps1x_vertex_shader_create(NULL, NULL, NULL) == NULL);
  size_t n = 9;
  CHECK(ps1x_vertex_shader_ok(NULL) == 0);
  CHECK(strcmp(ps1x_vertex_shader_error(NULL), "") == 0);
  CHECK(strcmp(ps1x_vertex_shader_glsl(NULL, &n), "") == 0 && n == 0);
  CHECK(ps1x_vertex_shader_attribute_count(NULL) == 0);
  CHECK(ps1x_vertex_shader_varying(NULL, 0, &v) == PS1X_ERROR_INVALID_ARGUMENT);
  ps1x_vertex_shader_destroy(NULL);
}

static void test_null_handles(void) {
  size_t n = 7;
  ps1x_message m = PS1X_INIT(m);
  ps1x_reflection refl = PS1X_INIT(refl);
  CHECK(ps1x_compile(NULL, 3, "x.psh", NULL) == NULL);
  CHECK(ps1x_compile_bytecode(NULL, 3, "x.pso", NULL) == NULL);
  CHECK(ps1x_result_ok(NULL) == 0);
  CHECK(ps1x_result_version_code(NULL) == 0);
  CHECK(ps1x_result_error_count(NULL) == 0 && ps1x_result_warning_count(NULL) == 0);
  CHECK(strcmp(ps1x_result_diagnostics(NULL), "") == 0);
  CHECK(ps1x_result_message_count(NULL) == 0);
  CHECK(ps1x_result_message(NULL, 0, &m) == PS1X_ERROR_INVALID_ARGUMENT);
  CHECK(ps1x_result_spirv(NULL, &n) == NULL && n == 0);
  n = 7;
  CHECK(strcmp(ps1x_result_glsl(NULL, &n), "") == 0 && n == 0);
  CHECK(ps1x_result_reflection(NULL, &refl) == PS1X_ERROR_INVALID_ARGUMENT);
  CHECK(ps1x_compile_options_set_precision(NULL, "float") == PS1X_ERROR_INVALID_ARGUMENT);
  CHECK(ps1x_compile_options_add_define(NULL, "A", NULL) == PS1X_ERROR_INVALID_ARGUMENT);
  ps1x_compile_options* o = ps1x_compile_options_create();
  CHECK(ps1x_compile_options_set_precision(o, NULL) == PS1X_ERROR_INVALID_ARGUMENT);
  CHECK(ps1x_compile_options_set_texture_type(o, 6, PS1X_TEXTURE_2D) ==
        PS1X_ERROR_INVALID_ARGUMENT);
  CHECK(ps1x_compile_options_set_texture_type(o, -1, PS1X_TEXTURE_2D) ==
        PS1X_ERROR_INVALID_ARGUMENT);
  CHECK(ps1x_compile_options_set_texture_type(o, 0, (ps1x_texture_type)9) ==
        PS1X_ERROR_INVALID_ARGUMENT);
  CHECK(ps1x_compile_options_set_projected(o, 0, 256) == PS1X_ERROR_INVALID_ARGUMENT);
  CHECK(ps1x_compile_options_set_option(o, (ps1x_option)42, 1) == PS1X_ERROR_INVALID_ARGUMENT);
  CHECK(ps1x_compile_options_add_include_dir(o, NULL) == PS1X_ERROR_INVALID_ARGUMENT);
  ps1x_resource_layout l = PS1X_INIT(l);
  CHECK(ps1x_compile_options_get_layout(NULL, &l) == PS1X_ERROR_INVALID_ARGUMENT);
  CHECK(ps1x_compile_options_set_layout(NULL, &l) == PS1X_ERROR_INVALID_ARGUMENT);
  CHECK(ps1x_compile_options_get_layout(o, NULL) == PS1X_ERROR_INVALID_ARGUMENT);
  ps1x_compile_options_destroy(o);
  ps1x_compile_options_destroy(NULL);
  ps1x_compile_result_destroy(NULL);
}

int main(void) {
  test_version();
  test_valid_shader();
  test_invalid_shader();
  test_option_errors();
  test_defines();
  test_bytecode();
  test_struct_size();
  test_default_layout();
  test_layout();
  test_layout_struct_size();
  test_vertex_shader();
  test_vertex_defaults();
  test_null_handles();
  printf("c_api_test: %d failures\n", failures);
  return failures == 0 ? 0 : 1;
}
