/* The C API of <ps1x/ps1x_c.h>, compiled as C99: compiling text and token streams, the
 * reflection of a valid shader, the diagnostics of invalid ones, record versioning through
 * struct_size, and NULL handles. Expected values are derived by hand from the ps.1.x rules,
 * the token encoding (docs/bytecode.md) and the fixed binding layout (docs/embedding.md).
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
  test_null_handles();
  printf("c_api_test: %d failures\n", failures);
  return failures == 0 ? 0 : 1;
}
