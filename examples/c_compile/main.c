/* ps1x from C: compiles the ps.1.1 and ps.1.4 shaders of the vulkan_renderer example through
 * <ps1x/ps1x_c.h> in the fixed8, fixed12 and clamp profiles and prints what a renderer needs
 * to bind each one (its inputs, samplers and constants) and the size of its SPIR-V. Then
 * compiles a broken shader and prints its diagnostics. Exits with 0 when the valid shaders
 * compile and the broken one is reported, else 1. */
#include <stdio.h>
#include <string.h>

#include "ps1x/ps1x_c.h"

static const char* const kShaders[][2] = {
    {"diffuse_1_1.psh",
     "ps.1.1\n"
     "tex t0\n"
     "mul r0, t0, c0\n"
     "mad_x2 r0.rgb, v0, c1, r0\n"},
    {"overdrive_1_4.psh",
     "ps.1.4\n"
     "texld r0, t0\n"
     "mul_x4 r2, r0, c0\n"
     "sub r2, r2, c1\n"
     "mad r0, v0, c1, r2\n"},
};
static const char* const kPrecisions[] = {"fixed8", "fixed12", "clamp"};

/* Prints the resources of a compiled shader; returns 0 when its reflection is missing. */
static int print_interface(const ps1x_compile_result* r) {
  ps1x_reflection refl = PS1X_INIT(refl);
  if (ps1x_result_reflection(r, &refl) != PS1X_OK) return 0;
  for (size_t i = 0; i < refl.input_count; ++i) {
    ps1x_input_info in = PS1X_INIT(in);
    if (ps1x_result_input(r, i, &in) == PS1X_OK)
      printf("    input %s at location %u\n", in.name, (unsigned)in.location);
  }
  for (size_t i = 0; i < refl.stage_count; ++i) {
    ps1x_stage_info s = PS1X_INIT(s);
    if (ps1x_result_stage(r, i, &s) == PS1X_OK && s.sampled)
      printf("    stage %d: sampler at set %u, binding %u\n", s.stage, (unsigned)s.set,
             (unsigned)s.binding);
  }
  for (size_t i = 0; i < refl.constant_count; ++i) {
    ps1x_constant_info c = PS1X_INIT(c);
    if (ps1x_result_constant(r, i, &c) == PS1X_OK)
      printf("    c%d at offset %u of the uniform block (set %u, binding %u)\n", c.index,
             (unsigned)c.offset, (unsigned)refl.uniform_set, (unsigned)refl.uniform_binding);
  }
  return 1;
}

int main(void) {
  int ok = 1;
  printf("ps1x %s\n", ps1x_version_string());
  for (size_t s = 0; s < sizeof(kShaders) / sizeof(kShaders[0]); ++s) {
    for (size_t p = 0; p < sizeof(kPrecisions) / sizeof(kPrecisions[0]); ++p) {
      ps1x_compile_options* options = ps1x_compile_options_create();
      ps1x_compile_options_set_precision(options, kPrecisions[p]);
      ps1x_compile_result* r =
          ps1x_compile(kShaders[s][1], PS1X_NUL_TERMINATED, kShaders[s][0], options);
      ps1x_compile_options_destroy(options);
      size_t words = 0;
      const uint32_t* spirv = ps1x_result_spirv(r, &words);
      if (!ps1x_result_ok(r) || spirv == NULL || spirv[0] != 0x07230203u) {
        fputs(ps1x_result_diagnostics(r), stderr);
        ok = 0;
      } else {
        printf("%s in %s: %zu SPIR-V words\n", kShaders[s][0], kPrecisions[p], words);
        if (p == 0 && !print_interface(r)) ok = 0;
      }
      ps1x_compile_result_destroy(r);
    }
  }

  /* A misspelt instruction: the diagnostics name the file, line and column. */
  ps1x_compile_result* bad = ps1x_compile("ps.1.4\ntexld r0, t0\nmull r0, r0, c0\n",
                                          PS1X_NUL_TERMINATED, "typo.psh", NULL);
  ps1x_message m = PS1X_INIT(m);
  if (ps1x_result_ok(bad) || ps1x_result_message(bad, 0, &m) != PS1X_OK) {
    ok = 0;
  } else {
    printf("typo.psh: %s at line %u, column %u:\n%s", m.code, (unsigned)m.line, (unsigned)m.column,
           ps1x_result_diagnostics(bad));
  }
  ps1x_compile_result_destroy(bad);
  return ok ? 0 : 1;
}
