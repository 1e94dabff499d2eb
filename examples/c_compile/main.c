/* ps1x from C: compiles the ps.1.1 and ps.1.4 shaders of the vulkan_renderer example through
 * <ps1x/ps1x_c.h> in the fixed8, fixed12 and clamp profiles, with the same resource layout
 * (textures in set 1 from binding 3, c0-c7 in push constants, v0 at location 4, flat colours,
 * the unrounded output), and makes the pass-through vertex shader for a vertex with a diffuse
 * colour and a 2D coordinate set. It prints what a renderer needs to bind each one and checks
 * that the reflection reports the layout asked for. Then compiles a broken shader and prints
 * its diagnostics. Exits with 0 when every check passes, else 1. */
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

/* The layout of the example's pipeline. */
enum { kTextureSet = 1, kFirstTextureBinding = 3, kInputBase = 4 };

static int set_layout(ps1x_compile_options* options) {
  ps1x_resource_layout layout = PS1X_INIT(layout);
  if (ps1x_compile_options_get_layout(options, &layout) != PS1X_OK) return 0;
  for (uint32_t s = 0; s < 6; ++s) {
    layout.textures[s].set = kTextureSet;
    layout.textures[s].binding = kFirstTextureBinding + s;
  }
  layout.push_constants = 1; /* c0..c7: 128 bytes at offset 0 */
  layout.input_location_base = kInputBase;
  layout.flat_colors = 1;               /* D3DSHADE_FLAT */
  layout.output = PS1X_OUTPUT_SATURATE; /* the target's conversion rounds */
  return ps1x_compile_options_set_layout(options, &layout) == PS1X_OK;
}

/* Prints the resources of a compiled shader and checks them against the layout; returns 0
 * when the reflection is missing or reports another layout. */
static int check_interface(const ps1x_compile_result* r, int print) {
  int ok = 1;
  ps1x_reflection refl = PS1X_INIT(refl);
  if (ps1x_result_reflection(r, &refl) != PS1X_OK) return 0;
  for (size_t i = 0; i < refl.input_count; ++i) {
    ps1x_input_info in = PS1X_INIT(in);
    if (ps1x_result_input(r, i, &in) != PS1X_OK) return 0;
    if (print)
      printf("    input %s at location %u%s\n", in.name, (unsigned)in.location,
             in.flat ? " (flat)" : "");
    /* v0 at the base, t# at base + 2 + # */
    uint32_t expected = in.kind == PS1X_INPUT_COLOR ? kInputBase + (uint32_t)in.index
                                                    : kInputBase + 2 + (uint32_t)in.index;
    ok &= in.location == expected && in.flat == (in.kind == PS1X_INPUT_COLOR);
  }
  for (size_t i = 0; i < refl.stage_count; ++i) {
    ps1x_stage_info s = PS1X_INIT(s);
    if (ps1x_result_stage(r, i, &s) != PS1X_OK) return 0;
    if (!s.sampled) continue;
    if (print)
      printf("    stage %d: sampler at set %u, binding %u\n", s.stage, (unsigned)s.set,
             (unsigned)s.binding);
    ok &= s.set == kTextureSet && s.binding == kFirstTextureBinding + (uint32_t)s.stage;
  }
  if (print && refl.has_push_constants)
    printf("    push constants: bytes %u to %u of the fragment stage\n",
           (unsigned)refl.push_constant_offset,
           (unsigned)(refl.push_constant_offset + refl.push_constant_size));
  for (size_t i = 0; i < refl.constant_count; ++i) {
    ps1x_constant_info c = PS1X_INIT(c);
    if (ps1x_result_constant(r, i, &c) != PS1X_OK) return 0;
    if (print) printf("    c%d at push-constant offset %u\n", c.index, (unsigned)c.offset);
    ok &= c.offset == 16u * (uint32_t)c.index;
  }
  ok &= refl.has_push_constants && refl.constants_in_push_constants &&
        refl.push_constant_offset == 0 && refl.push_constant_size == 128;
  ok &= !refl.has_uniform_block && refl.output == PS1X_OUTPUT_SATURATE;
  if (!ok) fprintf(stderr, "the reflection does not report the layout asked for\n");
  return ok;
}

/* The pass-through vertex shader for a vertex with position, diffuse colour and one 2D
 * coordinate set, flat shaded; prints the attributes it reads. */
static int make_vertex_shader(const ps1x_compile_result* r, int print) {
  ps1x_vertex_outputs outputs = PS1X_INIT(outputs);
  outputs.diffuse = 1;
  outputs.texcoord_components[0] = 2;
  outputs.flat_shading = 1;
  ps1x_vertex_shader* vs = ps1x_vertex_shader_create(r, &outputs, NULL);
  int ok = ps1x_vertex_shader_ok(vs);
  size_t words = 0;
  const uint32_t* spirv = ps1x_vertex_shader_spirv(vs, &words);
  if (!ok || spirv == NULL || spirv[0] != 0x07230203u) {
    fprintf(stderr, "vertex shader: %s\n", ps1x_vertex_shader_error(vs));
    ok = 0;
  } else if (print) {
    printf("    vertex shader: %zu SPIR-V words, attributes", words);
    for (size_t i = 0; i < ps1x_vertex_shader_attribute_count(vs); ++i) {
      ps1x_vertex_attribute a = PS1X_INIT(a);
      if (ps1x_vertex_shader_attribute(vs, i, &a) == PS1X_OK)
        printf(" %s (location %u, %u floats)", a.name, (unsigned)a.location,
               (unsigned)a.components);
    }
    printf("\n");
  }
  ps1x_vertex_shader_destroy(vs);
  return ok;
}

int main(void) {
  int ok = 1;
  printf("ps1x %s\n", ps1x_version_string());
  for (size_t s = 0; s < sizeof(kShaders) / sizeof(kShaders[0]); ++s) {
    for (size_t p = 0; p < sizeof(kPrecisions) / sizeof(kPrecisions[0]); ++p) {
      ps1x_compile_options* options = ps1x_compile_options_create();
      ps1x_compile_options_set_precision(options, kPrecisions[p]);
      if (!set_layout(options)) ok = 0;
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
        if (!check_interface(r, p == 0) || !make_vertex_shader(r, p == 0)) ok = 0;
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
