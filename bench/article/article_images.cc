// Renders the chapter's shaders (testdata/article/*.json) for the README: per scene the
// reference interpreter's image in fixed8 and in float, and the ideal image computed in double
// precision with the exact function from the same inputs. Prints, per scene and profile, the
// largest difference from the ideal and the allowance of article_cases.h.
//
//   ps1x_article_images [ARTICLE_DIR [OUT_DIR]]
//
// ARTICLE_DIR defaults to testdata/article, OUT_DIR to ARTICLE_DIR/images. Images are PNG,
// opaque (the shaders' alpha is not shown), named NAME.fixed8.png, NAME.float.png and
// NAME.ideal.png.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/article/article_cases.h"
#include "runtime/scene/image_io.h"
#include "runtime/scene/scene_loader.h"

namespace {

using ps1x::article::Allowance;
using ps1x::article::CaseNames;
using ps1x::article::IdealImage;

bool Write(const std::string& path, int w, int h, std::vector<uint8_t> rgba) {
  for (size_t i = 3; i < rgba.size(); i += 4) rgba[i] = 255;
  if (ps1x::Status written = ps1x::scene::WriteRgba8Image(path, w, h, rgba.data()); !written) {
    std::fprintf(stderr, "%s: %s\n", path.c_str(), written.error().message.c_str());
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path dir = argc > 1 ? argv[1] : "testdata/article";
  std::filesystem::path out_dir = argc > 2 ? std::filesystem::path(argv[2]) : dir / "images";
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  int status = 0;
  std::printf("%-18s %-7s %12s %12s\n", "scene", "profile", "max |error|", "allowance");
  for (const std::string& name : CaseNames()) {
    std::string path = (dir / (name + ".json")).string();
    ps1x::scene::LoadResult r = ps1x::scene::LoadScene(path);
    if (!r.scene) {
      std::fprintf(stderr, "%s", r.messages.c_str());
      status = 1;
      continue;
    }
    const ps1x::scene::LoadedScene& s = *r.scene;
    const int w = s.scene.width, h = s.scene.height;
    auto ideal = IdealImage(name, s);
    std::vector<uint8_t> ideal8;
    for (const auto& p : *ideal) {
      for (double c : p) ideal8.push_back(uint8_t(std::lround(std::clamp(c, 0.0, 1.0) * 255.0)));
      ideal8.push_back(255);
    }
    if (!Write((out_dir / (name + ".ideal.png")).string(), w, h, ideal8)) status = 2;
    for (const char* profile : {"fixed8", "float"}) {
      auto model = ps1x::ResolveNumericModel(profile, s.program.version.code());
      ps1x::interp::Output out;
      // Only the UNORM8 image is read.
      ps1x::interp::Options run_options;
      run_options.write_color = false;
      ps1x::Status rendered = ps1x::scene::RenderReference(s, *model, &out, run_options);
      if (!rendered) {
        std::fprintf(stderr, "%s: %s\n", path.c_str(), rendered.error().message.c_str());
        status = 1;
        continue;
      }
      double worst = 0;
      for (size_t i = 0; i < ideal->size(); ++i)
        for (int c = 0; c < 3; ++c)
          worst = std::max(worst, std::abs(out.rgba8[i][c] / 255.0 - (*ideal)[i][c]));
      std::printf("%-18s %-7s %12.4f %12.4f\n", name.c_str(), profile, worst,
                  *Allowance(name, s, *model));
      std::vector<uint8_t> rgba;
      for (const auto& p : out.rgba8) rgba.insert(rgba.end(), p.begin(), p.end());
      if (!Write((out_dir / (name + "." + profile + ".png")).string(), w, h, rgba)) status = 2;
    }
  }
  return status;
}
