// Loading a scene: the scene file and the shader, the shader compiled, the scene checked against
// what the shader reads, and the textures and per-pixel inputs built (scene_textures.cc);
// the reference render and the expectation checks are in scene_probes.cc.
#include "runtime/scene/scene_loader.h"

#include <memory>
#include <string>
#include <vector>

#include "frontend/bytecode/input.h"
#include "frontend/frontend.h"
#include "frontend/ir/analysis.h"
#include "frontend/source.h"
#include "runtime/geometry/raster.h"
#include "runtime/io/file_io.h"
#include "runtime/scene/json_locator.h"

namespace ps1x::scene {
namespace {

Result<std::string> ReadFile(const std::string& path) {
  Result<std::string> text = ReadInputFile(path);
  if (!text)
    return Error{text.error().kind,
                 "cannot read '" + io::ShowPath(path) + "': " + text.error().message};
  return text;
}

// Every profile the scene names must resolve for the shader's version; expect entries are
// matched by the resolved (Describe) name, so "default" there means fixed8 or fixed12.
void CheckPrecisions(Scene& scene, int version, const SourceFile& file, Diagnostics& diags) {
  JsonLocator loc(file.text());
  auto check = [&](std::string& name, const std::string& path) {
    auto m = ResolveNumericModel(name, version);
    if (!m) {
      uint32_t at = loc.Find(path);
      diags.AddError({at, at + 1}, kBadValue, path + ": " + m.error().message);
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
  const ir::Access access = ir::Analyze(program);
  ShaderUse u;
  for (const ir::Constant& c : program.defs)
    if (c.index < 8) u.defined[c.index] = true;
  for (size_t i = 0; i < u.constants.size(); ++i)
    u.constants[i] = access.const_read[i] && !u.defined[i];
  for (size_t i = 0; i < u.colors.size(); ++i) u.colors[i] = access.color_read[i] != 0;
  for (size_t n = 0; n < access.stages.size(); ++n) {
    const ir::StageAccess& stage = access.stages[n];
    u.texcoords[n] = stage.coord_mask != 0 || stage.coords_by_texture_type;
    u.sampled[n] = stage.sampled;
    u.bumpenv[n] = stage.bump_matrix;
    u.luminance[n] = stage.bump_luminance;
    u.projects[n] = stage.projectable_fetch;
  }
  u.writes_depth = access.writes_depth;
  u.discards = access.discards;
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

namespace {

// A gradient input: its corners, which the interpreter evaluates itself (the same values as
// the pixel array, which the Vulkan runtime reads); a geometry input: the rasterizer's array.
void SetInput(const Input& input, const std::vector<tex::Float4>& pixels, interp::PixelInput* p) {
  p->value = input.top_left;
  if (!input.gradient) return;
  if (input.from_geometry)
    p->pixels = pixels;
  else
    p->gradient = interp::Gradient{input.top_left, input.top_right, input.bottom_left};
}

}  // namespace

interp::Inputs LoadedScene::MakeInputs() const {
  interp::Inputs in;
  in.width = scene.width;
  in.height = scene.height;
  for (auto& [i, input] : scene.colors) SetInput(input, color_pixels[i], &in.colors[i]);
  for (auto& [i, input] : scene.texcoords) SetInput(input, texcoord_pixels[i], &in.texcoords[i]);
  for (auto& [i, c] : scene.constants) in.constants[i] = c;
  in.stages = stages;
  in.clear = scene.clear;
  in.post = scene.post;
  in.post_values = scene.post_values;
  if (scene.fog_input) {
    SetInput(*scene.fog_input, fog_pixels, &in.fog);
  }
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
  std::string shader_text;
  std::string shader_name;
  if (scene->has_shader_source) {
    shader_text = scene->shader_source;
    shader_name = name + ":shader_source";
  } else {
    shader_name = scene->shader_path;
    Result<std::string> read = ReadFile(scene->shader_path);
    if (!read) {
      JsonLocator loc(scene_file->text());
      uint32_t at = loc.Find("shader");
      scene_diags.AddError({at, at + 1}, kFileError, "shader: " + read.error().message);
      return finish(nullptr, nullptr);
    }
    shader_text = std::move(*read);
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
    tex::StageState& st = loaded.stages[s];
    if (t.source != TextureSource::kNone && loaded.use.sampled[s]) {
      auto tex = BuildTexture(t, options.read_image);
      if (!tex) {
        uint32_t at = loc.Find("textures." + std::to_string(s));
        scene_diags.AddError({at, at + 1},
                             t.source == TextureSource::kImage ? kFileError : kTextureData,
                             "textures." + std::to_string(s) + ": " + tex.error().message);
        continue;
      }
      st.texture = std::make_shared<const tex::Texture>(std::move(*tex));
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
  auto fill = [&](const Input& in, std::vector<tex::Float4>* px) {
    if (!in.gradient || in.from_geometry) return;
    px->resize(size_t(scene->width) * scene->height);
    for (int y = 0; y < scene->height; ++y)
      for (int x = 0; x < scene->width; ++x)
        (*px)[size_t(y) * scene->width + x] = in.At(x, y, scene->width, scene->height);
  };
  for (auto& [i, in] : scene->colors) fill(in, &loaded.color_pixels[i]);
  for (auto& [i, in] : scene->texcoords) fill(in, &loaded.texcoord_pixels[i]);
  if (scene->fog_input) fill(*scene->fog_input, &loaded.fog_pixels);

  // Geometry: project the mesh and rasterize it with the per-vertex outputs.
  if (scene->geometry) {
    const geometry::GeometrySpec& g = *scene->geometry;
    Result<geometry::DrawableMesh> mesh =
        geometry::Prepare(g, geometry::BuildMesh(g), scene->width, scene->height);
    if (!mesh) {
      uint32_t at = loc.Find("geometry");
      scene_diags.AddError({at, at + 1}, kBadValue, "geometry: " + mesh.error().message);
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
  Result<std::string> text = ReadFile(path);
  if (!text) {
    LoadResult r;
    r.messages =
        path + ": error: " + text.error().message + " [E" + std::to_string(kFileError) + "]\n";
    r.errors = 1;
    return r;
  }
  return LoadSceneText(path, std::move(*text), options);
}

std::vector<std::string> ScenePrecisions(const Scene& scene) {
  if (scene.precisions.empty()) return {"default"};
  return scene.precisions;
}

}  // namespace ps1x::scene
