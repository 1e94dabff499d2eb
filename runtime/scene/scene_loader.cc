#include "runtime/scene/scene_loader.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "frontend/bytecode/input.h"
#include "frontend/frontend.h"
#include "frontend/source.h"
#include "runtime/geometry/raster.h"
#include "runtime/interpreter/semantics.h"
#include "runtime/io/file_io.h"
#include "runtime/scene/json_locator.h"

namespace ps1x::scene {
namespace {

using ir::Opcode;
using ir::RegFile;

bool ReadFile(const std::string& path, std::string* text, std::string* error) {
  if (ReadInputFile(path, text, error)) return true;
  *error = "cannot read '" + io::ShowPath(path) + "': " + *error;
  return false;
}

// Every profile the scene names must resolve for the shader's version; expect entries are
// matched by the resolved (Describe) name, so "default" there means fixed8 or fixed12.
void CheckPrecisions(Scene& scene, int version, const SourceFile& file, Diagnostics& diags) {
  JsonLocator loc(file.text());
  auto check = [&](std::string& name, const std::string& path) {
    std::string error;
    auto m = ResolveNumericModel(name, version, &error);
    if (!m) {
      uint32_t at = loc.Find(path);
      diags.AddError({at, at + 1}, kBadValue, path + ": " + error);
      return;
    }
    name = Describe(*m);
  };
  const std::string key = loc.Has("precisions") ? "precisions" : "precision";
  for (size_t i = 0; i < scene.precisions.size(); ++i) {
    std::string copy = scene.precisions[i];
    check(copy, key);
  }
  for (size_t e = 0; e < scene.expect.size(); ++e)
    for (size_t i = 0; i < scene.expect[e].precisions.size(); ++i)
      check(scene.expect[e].precisions[i], "expect." + std::to_string(e) + ".precision");
}

}  // namespace

ShaderUse FindShaderUse(const ir::Program& program) {
  ShaderUse u;
  const bool v14 = program.version.code() >= 14;
  for (const ir::Constant& c : program.defs)
    if (c.index < 8) u.defined[c.index] = true;
  for (const ir::Instruction& ins : program.instructions) {
    for (int i = 0; i < ins.num_src; ++i) {
      const ir::Register& reg = ins.src[i].reg;
      if (reg.file == RegFile::kConst && reg.index < 8 && !u.defined[reg.index])
        u.constants[reg.index] = true;
      if (reg.file == RegFile::kInput && reg.index < 2) u.colors[reg.index] = true;
      // ps.1.4 t# are coordinate iterators (texld, texcrd); in 1.0-1.3 a t# source is a
      // register written by an earlier texture instruction.
      if (v14 && reg.file == RegFile::kTexture && reg.index < 6) u.texcoords[reg.index] = true;
    }
    const int m = ins.dst.reg.index;
    if (!ins.has_dst || m >= 6) continue;
    if (ins.op == Opcode::kTexdepth || ins.op == Opcode::kTexm3x2depth) u.writes_depth = true;
    if (ins.op == Opcode::kTexkill) u.discards = true;
    if (v14) {
      if (ins.op == Opcode::kTexld) u.sampled[m] = true;
      if (ins.op == Opcode::kBem) u.bumpenv[m] = true;
      if (ins.op == Opcode::kTexkill && ins.dst.reg.file == RegFile::kTexture)
        u.texcoords[m] = true;
      continue;
    }
    if (!ir::IsTexture(ins.op)) continue;
    if (ir::Info(ins.op).reads_own_coords()) u.texcoords[m] = true;
    if (ir::Info(ins.op).samples_stage()) u.sampled[m] = true;
    if (ins.op == Opcode::kTexbem || ins.op == Opcode::kTexbeml) {
      u.bumpenv[m] = true;
      u.projects[m] = true;
    }
    if (ins.op == Opcode::kTex) u.projects[m] = true;
    if (ins.op == Opcode::kTexbeml) u.luminance[m] = true;
  }
  return u;
}

void CheckResources(const Scene& scene, const ShaderUse& use, const SourceFile& file,
                    Diagnostics& diags) {
  JsonLocator loc(file.text());
  auto span = [&](const std::string& path) {
    uint32_t b = loc.Find(path);
    return Span{b, b + 1};
  };
  auto error = [&](const std::string& path, const std::string& msg) {
    diags.AddError(span(path), kMissingResource, msg);
  };
  auto warn = [&](const std::string& path, const std::string& msg) {
    diags.AddWarning(span(path), kUnusedResource, msg);
  };

  for (int i = 0; i < 8; ++i) {
    std::string name = "c" + std::to_string(i);
    bool given = scene.constants.count(i) > 0;
    if (use.constants[i] && !given)
      error("constants", "the shader reads constant " + name +
                             " but the scene does not set it (add \"" + name +
                             "\": [x, y, z, w] to \"constants\")");
    if (given && !use.constants[i])
      warn("constants." + name,
           use.defined[i] ? "constant " + name + " is ignored: the shader's def overrides it"
                          : "constant " + name + " is never read by the shader");
  }
  for (int i = 0; i < 2; ++i) {
    std::string name = "v" + std::to_string(i);
    bool given = scene.colors.count(i) > 0;
    if (use.colors[i] && !given)
      error("inputs", "the shader reads colour input " + name +
                          " but the scene does not give it (add \"" + name + "\" to \"inputs\")");
    if (given && !use.colors[i])
      warn("inputs." + name, "input " + name + " is never read by the shader");
  }
  for (int i = 0; i < 6; ++i) {
    std::string name = "t" + std::to_string(i);
    bool given = scene.texcoords.count(i) > 0;
    if (use.texcoords[i] && !given)
      error("inputs", "the shader reads texture coordinate set " + name +
                          " but the scene does not give it (add \"" + name + "\" to \"inputs\")");
    if (given && !use.texcoords[i])
      warn("inputs." + name, "texture coordinate set " + name + " is never read by the shader");
  }
  for (int s = 0; s < 6; ++s) {
    std::string path = "textures." + std::to_string(s);
    std::string name = "stage " + std::to_string(s);
    auto it = scene.textures.find(s);
    const Texture* t = it == scene.textures.end() ? nullptr : &it->second;
    if (use.sampled[s] && (!t || t->source == TextureSource::kNone))
      error(t ? path : "textures",
            "the shader samples " + name + " but the scene gives it no texture (add \"" +
                std::to_string(s) + "\" to \"textures\" with image, texels, solid or generate)");
    if (use.bumpenv[s] && (!t || !t->bumpenv))
      error(t ? path : "textures", "the shader reads the bump-environment matrix of " + name +
                                       " but the scene gives no \"bumpenv\" for it");
    if (use.luminance[s] && (!t || !t->lscale || !t->loffset))
      error(t ? path : "textures", "the shader reads the bump luminance of " + name +
                                       " but the scene lacks its \"lscale\" or \"loffset\"");
    if (!t) continue;
    if (t->source != TextureSource::kNone && !use.sampled[s])
      warn(path, "the texture of " + name + " is never sampled by the shader");
    if (t->bumpenv && !use.bumpenv[s])
      warn(path + ".bumpenv", "the bump-environment matrix of " + name + " is never read");
    if ((t->lscale || t->loffset) && !use.luminance[s])
      warn(path, "the bump luminance (lscale, loffset) of " + name + " is never read");
    if (t->projected != 0 && !use.projects[s])
      warn(path + ".projected",
           "projection of " + name + " has no effect: only ps.1.0-1.3 tex and texbem(l) project");
  }
}

interp::Texture GenerateNormalizeCube(int size, TexelFormat format) {
  const bool signed_format = format == TexelFormat::kQ8w8v8u8;
  const int n = size;
  std::vector<double> codes;
  codes.reserve(size_t(n) * n * 6 * 4);
  for (int face = 0; face < 6; ++face) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        // Vulkan cube addressing (spec "Cube Map Face Selection"): for face +X the texel at
        // (s, t) lies in direction (1, -tc, -sc) with sc = 2s - 1, tc = 2t - 1, and so on.
        double sc = 2.0 * (x + 0.5) / n - 1.0, tc = 2.0 * (y + 0.5) / n - 1.0;
        double d[3];
        switch (face) {
          case 0:
            d[0] = 1, d[1] = -tc, d[2] = -sc;
            break;  // +X
          case 1:
            d[0] = -1, d[1] = -tc, d[2] = sc;
            break;  // -X
          case 2:
            d[0] = sc, d[1] = 1, d[2] = tc;
            break;  // +Y
          case 3:
            d[0] = sc, d[1] = -1, d[2] = -tc;
            break;  // -Y
          case 4:
            d[0] = sc, d[1] = -tc, d[2] = 1;
            break;  // +Z
          default:
            d[0] = -sc, d[1] = -tc, d[2] = -1;
            break;  // -Z
        }
        double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        for (int c = 0; c < 3; ++c) {
          double v = d[c] / len;
          codes.push_back(signed_format ? std::round(v * 127.0)
                                        : std::round((v * 0.5 + 0.5) * 255.0));
        }
        codes.push_back(signed_format ? 127 : 255);
      }
    }
  }
  return *interp::MakeTexture(interp::TextureType::kCube, n, n, 1,
                              signed_format ? TexelFormat::kQ8w8v8u8 : TexelFormat::kRgba8,
                              std::move(codes));
}

interp::Texture GenerateChecker(const Texture& t) {
  std::vector<double> codes;
  codes.reserve(t.TexelCount() * 4);
  for (int y = 0; y < t.size[1]; ++y)
    for (int x = 0; x < t.size[0]; ++x) {
      int which = (x / t.cell[0] + y / t.cell[1]) % 2;
      for (int c = 0; c < 4; ++c) codes.push_back(t.colors[which][c]);
    }
  return *interp::MakeTexture(interp::TextureType::k2D, t.size[0], t.size[1], 1,
                              TexelFormat::kRgba8, std::move(codes));
}

interp::Texture GeneratePow(const Texture& t) {
  const int n = t.size[0];
  std::vector<double> codes;
  for (int i = 0; i < n; ++i) {
    double y = std::pow((i + 0.5) / n, t.exponent);
    if (t.bits == 16) {
      codes.push_back(std::round(y * 65535.0));
    } else {
      double k = std::round(y * 255.0);
      codes.insert(codes.end(), {k, k, k, 255.0});
    }
  }
  return *interp::MakeTexture(
      t.type == TextureType::k2D ? interp::TextureType::k2D : interp::TextureType::k1D, n, 1, 1,
      t.bits == 16 ? TexelFormat::kL16 : TexelFormat::kRgba8, std::move(codes));
}

std::optional<interp::Texture> BuildTexture(const Texture& t, const ImageReader& read_image,
                                            std::string* error) {
  std::optional<interp::Texture> out;
  switch (t.source) {
    case TextureSource::kNone:
      *error = "stage " + std::to_string(t.stage) + " has no texels";
      return std::nullopt;
    case TextureSource::kTexels:
      out = interp::MakeTexture(t.type, t.size[0], t.size[1], t.size[2], t.format, t.codes);
      break;
    case TextureSource::kSolid: {
      size_t n = t.type == TextureType::kCube ? 6 : 1;
      out = interp::MakeFloatTexture(t.type, 1, 1, 1, std::vector<interp::Float4>(n, t.solid));
      break;
    }
    case TextureSource::kImage: {
      Image image;
      if (!read_image) {
        *error = "image textures are not available in this program (no image reader)";
        return std::nullopt;
      }
      if (!read_image(t.image, &image, error)) return std::nullopt;
      if (t.type == TextureType::k1D && image.height != 1) {
        *error = "image '" + t.image + "' of a 1d texture must be one row high, not " +
                 std::to_string(image.height);
        return std::nullopt;
      }
      if (image.is_8bit) {
        std::vector<double> codes(image.rgba8.begin(), image.rgba8.end());
        out = interp::MakeTexture(t.type, image.width, image.height, 1, TexelFormat::kRgba8,
                                  std::move(codes));
      } else {
        std::vector<interp::Float4> texels(size_t(image.width) * image.height);
        for (size_t i = 0; i < texels.size(); ++i)
          for (int c = 0; c < 4; ++c) texels[i][c] = image.rgba[i * 4 + c];
        out = interp::MakeFloatTexture(t.type, image.width, image.height, 1, std::move(texels));
      }
      break;
    }
    case TextureSource::kGenerate:
      switch (t.generator) {
        case Generator::kNormalize:
          out = GenerateNormalizeCube(t.size[0], t.format);
          break;
        case Generator::kChecker:
          out = GenerateChecker(t);
          break;
        case Generator::kPow:
          out = GeneratePow(t);
          break;
      }
      break;
  }
  if (!out) {
    *error = "the texture of stage " + std::to_string(t.stage) + " has an invalid shape";
    return std::nullopt;
  }
  return out;
}

interp::Inputs LoadedScene::MakeInputs() const {
  interp::Inputs in;
  in.width = scene.width;
  in.height = scene.height;
  for (auto& [i, input] : scene.colors) {
    in.colors[i].value = input.top_left;
    if (input.gradient) in.colors[i].pixels = color_pixels[i];
  }
  for (auto& [i, input] : scene.texcoords) {
    in.texcoords[i].value = input.top_left;
    if (input.gradient) in.texcoords[i].pixels = texcoord_pixels[i];
  }
  for (auto& [i, c] : scene.constants) in.constants[i] = c;
  in.stages = stages;
  in.clear = scene.clear;
  return in;
}

LoadResult LoadSceneText(const std::string& name, std::string text, const LoadOptions& options) {
  LoadResult result;
  auto scene_file = std::make_shared<SourceFile>(name, std::move(text));
  Diagnostics scene_diags;
  std::optional<Scene> scene = ParseScene(*scene_file, scene_diags);
  auto finish = [&](const Diagnostics* shader_diags, const SourceFile* shader_file) {
    result.messages = scene_diags.Format(*scene_file);
    result.errors = scene_diags.error_count();
    result.warnings = scene_diags.warning_count();
    if (shader_diags && shader_file) {
      result.messages += shader_diags->Format(*shader_file);
      result.errors += shader_diags->error_count();
      result.warnings += shader_diags->warning_count();
    }
    return result;
  };
  if (!scene) return finish(nullptr, nullptr);
  if (options.max_frame_pixels > 0 &&
      int64_t(scene->width) * scene->height > options.max_frame_pixels) {
    JsonLocator loc(scene_file->text());
    uint32_t at = loc.Find("size");
    scene_diags.AddError({at, at + 1}, kBadValue,
                         "size: " + std::to_string(scene->width) + "x" +
                             std::to_string(scene->height) + " is more than the budget of " +
                             std::to_string(options.max_frame_pixels) +
                             " pixels (--max-frame-pixels raises it)");
    return finish(nullptr, nullptr);
  }

  // The shader.
  std::string shader_text, error;
  std::string shader_name;
  if (scene->has_shader_source) {
    shader_text = scene->shader_source;
    shader_name = name + ":shader_source";
  } else {
    shader_name = scene->shader_path;
    if (!ReadFile(scene->shader_path, &shader_text, &error)) {
      JsonLocator loc(scene_file->text());
      uint32_t at = loc.Find("shader");
      scene_diags.AddError({at, at + 1}, kFileError, "shader: " + error);
      return finish(nullptr, nullptr);
    }
  }
  // The shader may be text, a binary token stream (.pso) or a hex token list, recognised by
  // content as `ps1x compile` does; text is preprocessed with the scene's macros and folders.
  FrontendOptions frontend;
  for (const auto& [macro, value] : scene->defines)
    frontend.preprocess.defines.push_back({macro, value});
  frontend.preprocess.include_dirs = scene->include_dirs;
  bytecode::CompiledInput compiled = bytecode::CompileInput(shader_name, std::move(shader_text),
                                                            bytecode::InputFormat::kAuto, frontend);
  std::shared_ptr<const SourceFile> shader_file = compiled.file;
  const SourceFile* spans = shader_file.get();
  if (!compiled.program) return finish(&compiled.diagnostics, spans);

  LoadedScene loaded;
  loaded.program = std::move(*compiled.program);
  loaded.use = FindShaderUse(loaded.program);
  CheckResources(*scene, loaded.use, *scene_file, scene_diags);
  CheckPrecisions(*scene, loaded.program.version.code(), *scene_file, scene_diags);
  if (scene_diags.HasErrors()) return finish(&compiled.diagnostics, spans);

  // Textures and stage state.
  JsonLocator loc(scene_file->text());
  for (auto& [s, t] : scene->textures) {
    interp::StageState& st = loaded.stages[s];
    if (t.source != TextureSource::kNone && loaded.use.sampled[s]) {
      auto tex = BuildTexture(t, options.read_image, &error);
      if (!tex) {
        uint32_t at = loc.Find("textures." + std::to_string(s));
        scene_diags.AddError({at, at + 1},
                             t.source == TextureSource::kImage ? kFileError : kTextureData,
                             "textures." + std::to_string(s) + ": " + error);
        continue;
      }
      st.texture = std::make_shared<const interp::Texture>(std::move(*tex));
    }
    st.sampler.filter = t.filter;
    st.sampler.address = t.address;
    st.sampler.border = t.border;
    if (t.bumpenv) st.bumpenv = *t.bumpenv;
    if (t.lscale) st.lscale = *t.lscale;
    if (t.loffset) st.loffset = *t.loffset;
    st.projected = t.projected;
  }
  if (scene_diags.HasErrors()) return finish(&compiled.diagnostics, spans);

  // Gradients, evaluated once per pixel.
  auto fill = [&](const Input& in, std::vector<interp::Float4>* px) {
    if (!in.gradient || in.from_geometry) return;
    px->resize(size_t(scene->width) * scene->height);
    for (int y = 0; y < scene->height; ++y)
      for (int x = 0; x < scene->width; ++x)
        (*px)[size_t(y) * scene->width + x] = in.At(x, y, scene->width, scene->height);
  };
  for (auto& [i, in] : scene->colors) fill(in, &loaded.color_pixels[i]);
  for (auto& [i, in] : scene->texcoords) fill(in, &loaded.texcoord_pixels[i]);

  // Geometry: project the mesh and rasterize it with the per-vertex outputs.
  if (scene->geometry) {
    const geometry::GeometrySpec& g = *scene->geometry;
    std::string geometry_error;
    auto mesh =
        geometry::Prepare(g, geometry::BuildMesh(g), scene->width, scene->height, &geometry_error);
    if (!mesh) {
      uint32_t at = loc.Find("geometry");
      scene_diags.AddError({at, at + 1}, kBadValue, "geometry: " + geometry_error);
      return finish(&compiled.diagnostics, spans);
    }
    geometry::RasterResult raster = geometry::Rasterize(*mesh, scene->width, scene->height);
    for (int reg = 0; reg < 8; ++reg) {
      if (raster.attributes[size_t(reg)].empty()) continue;
      auto& px =
          reg < 2 ? loaded.color_pixels[size_t(reg)] : loaded.texcoord_pixels[size_t(reg - 2)];
      px.assign(raster.attributes[size_t(reg)].begin(), raster.attributes[size_t(reg)].end());
    }
    loaded.covered = std::move(raster.covered);
    loaded.mesh = std::move(*mesh);
  }

  loaded.scene = std::move(*scene);
  loaded.scene_file = scene_file;
  loaded.shader_file = shader_file;
  finish(&compiled.diagnostics, spans);
  result.scene = std::move(loaded);
  return result;
}

LoadResult LoadScene(const std::string& path, const LoadOptions& options) {
  std::string text, error;
  if (!ReadFile(path, &text, &error)) {
    LoadResult r;
    r.messages = path + ": error: " + error + " [E" + std::to_string(kFileError) + "]\n";
    r.errors = 1;
    return r;
  }
  return LoadSceneText(path, std::move(text), options);
}

std::vector<std::string> ScenePrecisions(const Scene& scene) {
  if (scene.precisions.empty()) return {"default"};
  return scene.precisions;
}

std::string RenderReference(const LoadedScene& scene, const NumericModel& model,
                            interp::Output* out) {
  interp::Inputs inputs = scene.MakeInputs();
  std::string error = interp::Run(scene.program, model, inputs, out);
  if (error.empty() && scene.mesh) ApplyCoverage(scene.covered, scene.scene.clear, out);
  return error;
}

void ApplyCoverage(const std::vector<uint8_t>& covered, const interp::Float4& clear,
                   interp::Output* out) {
  for (size_t i = 0; i < covered.size() && i < out->rgba8.size(); ++i) {
    if (covered[i]) continue;
    out->color[i] = clear;
    for (int c = 0; c < 4; ++c)
      out->rgba8[i][size_t(c)] = interp::sem::OutputUnorm8(clear[size_t(c)]);
    if (i < out->discarded.size()) out->discarded[i] = 0;
  }
}

std::vector<ProbeResult> CheckExpectations(const Scene& scene, const interp::Output& out,
                                           const std::string& profile,
                                           const std::vector<uint8_t>* covered) {
  std::vector<ProbeResult> results;
  for (const Expect& e : scene.expect) {
    ProbeResult p;
    p.expect = &e;
    p.applies = e.AppliesTo(profile);
    size_t i = size_t(e.pixel[1]) * out.width + e.pixel[0];
    if (i >= out.rgba8.size()) {
      p.passed = false;
      p.failures.push_back("pixel outside the image");
      results.push_back(std::move(p));
      continue;
    }
    p.rgba8 = out.rgba8[i];
    p.rgba = out.color[i];
    p.discarded = out.discarded[i] != 0;
    p.covered = covered == nullptr || (i < covered->size() && (*covered)[i] != 0);
    if (out.depth_written && i < out.depth.size()) p.depth = out.depth[i];
    if (!p.applies) {
      results.push_back(std::move(p));
      continue;
    }
    std::string where =
        "pixel [" + std::to_string(e.pixel[0]) + ", " + std::to_string(e.pixel[1]) + "]";
    if (e.covered && *e.covered != p.covered)
      p.failures.push_back(where + (*e.covered
                                        ? ": expected the mesh to cover the pixel, it does not"
                                        : ": expected the pixel outside the mesh, it is covered"));
    else if (!e.covered && !p.covered)
      p.failures.push_back(where +
                           ": not covered by the mesh (move the probe inside the mesh, or add "
                           "\"covered\": false to expect the clear colour there)");
    if (e.has_rgba8) {
      bool bad = false;
      for (int c = 0; c < 4; ++c)
        if (e.rgba8[c] && std::abs(int(p.rgba8[c]) - *e.rgba8[c]) > e.tolerance) bad = true;
      if (bad) {
        std::string want = "[", got = "[";
        for (int c = 0; c < 4; ++c) {
          want += (c ? ", " : "") + (e.rgba8[c] ? std::to_string(*e.rgba8[c]) : "null");
          got += (c ? ", " : "") + std::to_string(p.rgba8[c]);
        }
        p.failures.push_back(where + ": expected rgba8 " + want + "], got " + got +
                             "] (tolerance " + std::to_string(e.tolerance) + ")");
      }
    }
    if (e.depth) {
      if (!p.depth) {
        p.failures.push_back(where + ": expected depth " + std::to_string(*e.depth) +
                             ", but the shader writes no depth");
      } else if (!(std::fabs(*p.depth - *e.depth) <= e.depth_tolerance)) {
        std::ostringstream ss;
        ss.precision(9);
        ss << where << ": expected depth " << *e.depth << ", got " << *p.depth << " (tolerance "
           << e.depth_tolerance << ")";
        p.failures.push_back(ss.str());
      }
    }
    if (e.discarded && *e.discarded != p.discarded)
      p.failures.push_back(where + (*e.discarded
                                        ? ": expected the pixel to be discarded, it was kept"
                                        : ": expected the pixel to be kept, it was discarded"));
    p.passed = p.failures.empty();
    results.push_back(std::move(p));
  }
  return results;
}

}  // namespace ps1x::scene
