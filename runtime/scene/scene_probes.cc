// A loaded scene on the reference interpreter: the render with the mesh's coverage, and the
// check of the scene's expected pixels.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "frontend/semantics/semantics.h"
#include "runtime/scene/scene_loader.h"

namespace ps1x::scene {

Status RenderReference(const LoadedScene& scene, const NumericModel& model, interp::Output* out,
                       const interp::Options& options) {
  interp::Inputs inputs = scene.MakeInputs();
  std::string error = interp::Run(scene.program, model, inputs, out, options);
  if (!error.empty()) return Error{ErrorKind::kInvalidInput, error};
  if (scene.mesh) ApplyCoverage(scene.covered, scene.scene.clear, out);
  return {};
}

void ApplyCoverage(const std::vector<uint8_t>& covered, const tex::Float4& clear,
                   interp::Output* out) {
  for (size_t i = 0; i < covered.size() && i < out->rgba8.size(); ++i) {
    if (covered[i]) continue;
    if (i < out->color.size()) out->color[i] = clear;
    for (int c = 0; c < 4; ++c) out->rgba8[i][size_t(c)] = sem::OutputUnorm8(clear[size_t(c)]);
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
