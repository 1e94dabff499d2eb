// `ps1x trade SCENE... [--profiles P,P...] [--truth P] [--rounds N] [--repeat N] [--json]
//                     [--size N] [--device D]`
//
// What each step of accuracy costs on the user's own scenes. For every scene and profile:
//   - the GPU frame time relative to `float` on the device: medians of `rounds` interleaved
//     rounds of `repeat` timed draws per profile (GPU timestamps, pipeline creation excluded);
//   - the error relative to a truth profile (default: the shader version's hardware-like
//     default, fixed8 for ps.1.0-1.3 and fixed12 for ps.1.4), both rendered on the reference
//     interpreter: the largest and the mean difference of the RGBA8 codes (over every channel
//     of every covered pixel; a pixel discarded in one frame only differs by 255), and the
//     share of pixels where any channel differs.
// Exit codes: 0, 1 an invalid scene, 2 bad usage, 4 no usable Vulkan device.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "ps1x/ps1x.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/device_option.h"
#include "runtime/cli/output.h"

namespace ps1x::cli {
namespace {

using Json = nlohmann::ordered_json;

struct TradeOptions {
  std::vector<std::string> scenes;
  std::string profiles = "float,clamp,fixed8,fixed12";
  std::string truth = "default";
  int rounds = 3;
  int repeat = 5;
  bool json = false;
  int size = 0;  // 0: the scene's own size
  std::string device;
};

struct ErrorStats {
  int max = 0;
  double mean = 0;
  int64_t pixels_differing = 0;
  int64_t pixels = 0;
};

// One profile over all the scenes.
struct Summary {
  std::string name;
  std::vector<double> ratios;
  int max = 0;
  double mean_sum = 0;
  int64_t differing = 0, pixels = 0;
};

struct ProfileRow {
  std::string name;      // as given
  std::string resolved;  // the profile's description (SceneResult::precision)
  std::vector<double> times_ms;
  ErrorStats error;
};

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// `frame` against `truth`, over the covered pixels (all when `covered` is empty).
ErrorStats Compare(const Frame& frame, const Frame& truth, const std::vector<uint8_t>& covered) {
  ErrorStats e;
  double sum = 0;
  const size_t n = truth.rgba8.size() / 4;
  for (size_t i = 0; i < n && i < frame.rgba8.size() / 4; ++i) {
    if (!covered.empty() && !covered[i]) continue;
    ++e.pixels;
    const bool kill_a = !frame.discarded.empty() && frame.discarded[i];
    const bool kill_b = !truth.discarded.empty() && truth.discarded[i];
    int worst = 0;
    for (int c = 0; c < 4; ++c) {
      int d =
          kill_a != kill_b
              ? 255
              : std::abs(int(frame.rgba8[4 * i + size_t(c)]) - int(truth.rgba8[4 * i + size_t(c)]));
      worst = std::max(worst, d);
      sum += d;
    }
    e.max = std::max(e.max, worst);
    if (worst > 0) ++e.pixels_differing;
  }
  e.mean = e.pixels ? sum / double(4 * e.pixels) : 0;
  return e;
}

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  // Custom profiles contain commas ("range=8,step=1/4096"): a ';' separates them then.
  const char sep = text.find(';') != std::string::npos ? ';' : ',';
  for (char ch : text) {
    if (ch == sep) {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

std::string Fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string Percent(int64_t part, int64_t whole) {
  return whole ? Fixed(100.0 * double(part) / double(whole), 2) + "%" : "-";
}

int Trade(const TradeOptions& o) {
  const std::vector<std::string> names = SplitList(o.profiles);
  if (names.empty()) return Fail(kExitUsage, "--profiles names no profile");
  Json doc;
  doc["truth"] = o.truth;
  doc["settings"] = {{"rounds", o.rounds}, {"repeat", o.repeat}};
  Json scenes = Json::array();
  std::ostringstream text;
  bool device_printed = false;
  std::vector<Summary> summary;
  for (const std::string& path : o.scenes) {
    std::string scene_text;
    if (!ReadCommandLineFile(path, &scene_text)) return kExitUsage;
    if (o.size > 0) {
      // Drawn at SIZE x SIZE: the inputs are gradients over the quad (or the mesh), so only
      // the pixel count changes; the expectations name pixels of the old size and are dropped.
      Json j = Json::parse(scene_text, nullptr, /*allow_exceptions=*/false);
      if (j.is_object()) {
        j["size"] = {o.size, o.size};
        j.erase("expect");
        scene_text = j.dump();
      }
    }
    SceneLoadOptions load;
    load.max_frame_pixels = int64_t(4096) * 4096;  // the schema's limit; --size checks its own
    SceneLoad loaded = LoadSceneText(path, std::move(scene_text), load);
    std::fputs(loaded.diagnostics.c_str(), stderr);
    if (!loaded.scene) return kExitInvalidInput;
    const Scene& scene = *loaded.scene;
    const int version = loaded.info.version_code;

    // Both frames of a comparison come from the reference interpreter.
    auto reference = [&](const std::string& precision, SceneResult* r) {
      SceneOptions options;
      options.precision = precision;
      *r = RunScene(scene, options);
      return r->status == RunStatus::kOk || r->status == RunStatus::kFailed;
    };
    std::string error;
    if (!ResolvePrecision(o.truth, version, &error)) return Fail(kExitUsage, "--truth: " + error);
    SceneResult truth;
    if (!reference(o.truth, &truth)) return Fail(kExitInvalidInput, path + ": " + truth.error);

    // Frame times are relative to float, which is drawn whether listed or not.
    std::vector<ProfileRow> rows;
    for (const std::string& name : names) {
      if (!ResolvePrecision(name, version, &error))
        return Fail(kExitUsage, "--profiles: '" + name + "': " + error);
      rows.push_back({name, "", {}, {}});
    }
    auto measure = [&](ProfileRow* row) {
      SceneResult frame;
      if (!reference(row->name, &frame)) return Fail(kExitInvalidInput, path + ": " + frame.error);
      row->resolved = frame.precision;
      row->error = Compare(frame.frame, truth.frame, truth.covered);
      return int(kExitOk);
    };
    bool has_float = false;
    for (ProfileRow& row : rows) {
      if (int rc = measure(&row)) return rc;
      has_float = has_float || row.resolved == "float";
    }
    if (!has_float) {
      rows.insert(rows.begin(), {"float", "", {}, {}});
      if (int rc = measure(&rows.front())) return rc;
    }

    RunStatus status = RunStatus::kOk;
    Device* device = ProcessDevice(&status, &error);
    if (device == nullptr) {
      std::fprintf(stderr, "ps1x: error: %s\n", error.c_str());
      return status == RunStatus::kNoDevice ? kExitNoDevice : kExitInvalidInput;
    }
    for (int round = 0; round < o.rounds; ++round)
      for (ProfileRow& row : rows) {
        SceneOptions options;
        options.precision = row.name;
        options.backend = Backend::kVulkan;
        options.repeat = uint32_t(o.repeat);
        SceneResult drawn = RunScene(scene, options, device);
        if (drawn.status != RunStatus::kOk && drawn.status != RunStatus::kFailed) {
          std::fprintf(stderr, "ps1x: error: %s\n", drawn.error.c_str());
          return drawn.status == RunStatus::kNoDevice ? kExitNoDevice : kExitInvalidInput;
        }
        if (drawn.timing)
          row.times_ms.insert(row.times_ms.end(), drawn.timing->samples_ms.begin(),
                              drawn.timing->samples_ms.end());
      }
    double float_ms = 0;
    for (const ProfileRow& row : rows)
      if (row.resolved == "float") float_ms = Median(row.times_ms);

    if (!device_printed) {
      doc["device"] = DeviceText();
      text << "device: " << DeviceText() << "\n";
      device_printed = true;
    }
    text << "\n"
         << path << " (ps.1." << version % 10 << ", " << loaded.info.width << "x"
         << loaded.info.height << "): error against " << truth.precision
         << " on the reference interpreter, frame time against float on the device\n\n";
    text << "| profile | frame time / float | median ms | max diff (8-bit) | mean diff | pixels "
            "differing |\n|---|---|---|---|---|---|\n";
    Json sj;
    sj["scene"] = path;
    sj["version"] = "ps.1." + std::to_string(version % 10);
    sj["size"] = {loaded.info.width, loaded.info.height};
    sj["truth"] = truth.precision;
    Json pj = Json::array();
    for (const ProfileRow& row : rows) {
      const double ms = Median(row.times_ms);
      const double ratio = float_ms > 0 ? ms / float_ms : 0;
      text << "| " << row.resolved << " | " << Fixed(ratio, 2) << " | " << Fixed(ms, 3) << " | "
           << row.error.max << " | " << Fixed(row.error.mean, 4) << " | "
           << Percent(row.error.pixels_differing, row.error.pixels) << " |\n";
      auto sum = std::find_if(summary.begin(), summary.end(),
                              [&](const Summary& x) { return x.name == row.resolved; });
      if (sum == summary.end())
        sum = summary.insert(summary.end(), Summary{row.resolved, {}, 0, 0, 0, 0});
      sum->ratios.push_back(ratio);
      sum->max = std::max(sum->max, row.error.max);
      sum->mean_sum += row.error.mean;
      sum->differing += row.error.pixels_differing;
      sum->pixels += row.error.pixels;
      std::vector<double> sorted = row.times_ms;
      std::sort(sorted.begin(), sorted.end());
      pj.push_back({{"precision", row.resolved},
                    {"time_ms",
                     {{"median", ms},
                      {"min", sorted.empty() ? 0.0 : sorted.front()},
                      {"max", sorted.empty() ? 0.0 : sorted.back()},
                      {"runs", int(sorted.size())}}},
                    {"time_ratio_to_float", ratio},
                    {"error",
                     {{"max", row.error.max},
                      {"mean", row.error.mean},
                      {"pixels_differing", row.error.pixels_differing},
                      {"pixels", row.error.pixels},
                      {"share_differing", row.error.pixels ? double(row.error.pixels_differing) /
                                                                 double(row.error.pixels)
                                                           : 0.0}}}});
    }
    sj["profiles"] = std::move(pj);
    scenes.push_back(std::move(sj));
  }
  doc["scenes"] = std::move(scenes);
  if (o.scenes.size() > 1) {
    // Over the scenes: the median and the largest frame-time ratio, the largest error, the
    // mean of the scenes' mean errors and the share of all pixels that differ.
    text << "\nAll " << o.scenes.size()
         << " scenes:\n\n| profile | frame time / float, median (worst) | max diff (8-bit) | "
            "mean diff | pixels differing |\n|---|---|---|---|---|\n";
    Json all = Json::array();
    for (const Summary& x : summary) {
      const double median = Median(x.ratios);
      const double worst = *std::max_element(x.ratios.begin(), x.ratios.end());
      const double mean = x.mean_sum / double(x.ratios.size());
      text << "| " << x.name << " | " << Fixed(median, 2) << " (" << Fixed(worst, 2) << ") | "
           << x.max << " | " << Fixed(mean, 4) << " | " << Percent(x.differing, x.pixels) << " |\n";
      all.push_back({{"precision", x.name},
                     {"scenes", x.ratios.size()},
                     {"time_ratio_to_float", {{"median", median}, {"worst", worst}}},
                     {"error",
                      {{"max", x.max},
                       {"mean_of_means", mean},
                       {"pixels_differing", x.differing},
                       {"pixels", x.pixels}}}});
    }
    doc["summary"] = std::move(all);
  }
  if (o.json)
    std::printf("%s\n", doc.dump(2, ' ', false, Json::error_handler_t::replace).c_str());
  else
    std::fputs(text.str().c_str(), stdout);
  return kExitOk;
}

}  // namespace

Action AddTradeCommand(CLI::App& root) {
  auto o = std::make_shared<TradeOptions>();
  CLI::App* sub = root.add_subcommand(
      "trade", "for each profile, the frame time against float and the error against a truth");
  sub->add_option("SCENE", o->scenes, "scene files (JSON)")->required();
  sub->add_option("--profiles", o->profiles,
                  "profiles to compare, separated by ',' (by ';' when a custom profile has "
                  "commas); default float,clamp,fixed8,fixed12");
  sub->add_option("--truth", o->truth,
                  "the profile the errors are measured against (default: the version's "
                  "hardware-like default)");
  sub->add_option("--rounds", o->rounds, "interleaved rounds of draws per profile")
      ->check(CLI::Range(1, 100));
  sub->add_option("--repeat", o->repeat, "timed draws per round")->check(CLI::Range(1, 1000));
  sub->add_option("--size", o->size,
                  "draw every scene at SIZE x SIZE instead of its own size (its expected "
                  "pixels are then not checked)")
      ->check(CLI::Range(1, 4096));
  sub->add_flag("--json", o->json, "print the figures as one JSON object");
  AddDeviceOption(sub, &o->device);
  return [o] {
    if (int rc = ApplyDeviceOptionOrFail(o->device)) return rc;
    return Trade(*o);
  };
}

}  // namespace ps1x::cli
