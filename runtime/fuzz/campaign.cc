#include "runtime/fuzz/campaign.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include "frontend/ir/printer.h"
#include "frontend/semantics/numeric_model.h"
#include "runtime/compare/report.h"
#include "runtime/fuzz/metamorphic.h"
#include "runtime/fuzz/reduce.h"
#include "runtime/scene/scene_loader.h"

namespace ps1x::fuzz {
namespace {

using Json = nlohmann::ordered_json;

std::string VersionName(int code) {
  return "1." + std::to_string(code - 10);
}

// What one case gave in one profile.
struct ProfileResult {
  std::string profile;
  Verdict verdict = Verdict::kPass;
  size_t mismatched = 0;
  size_t arithmetic = 0;
  size_t filtering = 0;
  int max_diff = 0;
  int variants = 0;
  int variant_failures = 0;
  std::vector<Json> failures;  // written cases
};

struct CaseResult {
  bool ran = false;
  bool generator_bug = false;
  bool scene_error = false;
  std::string message;
  int version = 0;
  std::vector<std::string> opcodes;
  std::vector<ProfileResult> profiles;
  std::string device;
};

bool WriteFile(const std::filesystem::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
  return bool(f);
}

}  // namespace

bool QuantizedProfile(const std::string& profile, int version_code) {
  auto m = ResolveNumericModel(profile, version_code);
  return m && (m->clamp_range || m->quantizes());
}

Result<Verdict> CheckSceneText(const std::string& name, const Json& scene,
                               const std::string& profile, const compare::GpuRunner& gpu,
                               compare::CheckResult* result) {
  scene::LoadResult loaded = scene::LoadSceneText(name, scene.dump(2));
  if (!loaded.scene) return Error{ErrorKind::kInvalidInput, loaded.messages};
  auto model = ResolveNumericModel(profile, loaded.scene->program.version.code());
  if (!model) return model.error();
  compare::CheckOptions options;
  Status checked = compare::CrossCheck(*loaded.scene, *model, gpu, options, result);
  result->scene = name;
  if (!checked) return checked.error();
  return result->passed() ? Verdict::kPass : Verdict::kFail;
}

Verdict VerdictOf(const Result<Verdict>& checked) {
  if (checked) return *checked;
  return checked.error().kind == ErrorKind::kNoDevice ? Verdict::kNoDevice : Verdict::kInvalid;
}

Json RunCampaign(const CampaignOptions& o, const compare::GpuRunner& device_runner,
                 int* exit_code) {
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  // Device calls one at a time; everything else runs in parallel.
  std::mutex gpu_mutex;
  compare::GpuRunner gpu = [&](const compare::GpuRequest& req) {
    std::lock_guard<std::mutex> lock(gpu_mutex);
    return device_runner(req);
  };
  if (!o.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.out_dir, ec);
  }

  std::vector<CaseResult> results(o.count);
  std::atomic<uint64_t> next{0};
  std::atomic<bool> no_device{false}, timed_out{false};
  std::mutex log_mutex;
  std::atomic<uint64_t> done{0};
  auto log = [&](const std::string& line) {
    if (!o.progress) return;
    std::lock_guard<std::mutex> lock(log_mutex);
    o.progress(line);
  };

  // Reduces a failing (shader, scene) in `profile` and writes it out.
  auto write_failure = [&](const Case& c, const std::string& tag, const std::string& shader,
                           const Json& scene, const std::string& profile,
                           const compare::CheckResult& first) {
    Json entry;
    entry["index"] = c.index;
    entry["profile"] = profile;
    entry["kind"] = tag;
    entry["mismatched"] = first.diff.mismatched;
    entry["max_diff_8bit"] = first.diff.max_abs_diff_8bit;
    std::string final_shader = shader;
    Json final_scene = scene;
    if (o.reduce) {
      const std::string name = "fuzz-" + std::to_string(c.seed) + "-" + std::to_string(c.index);
      FailPredicate fails = [&](const std::string&, const Json& s) {
        compare::CheckResult r;
        return VerdictOf(CheckSceneText(name + ".json", s, profile, gpu, &r)) == Verdict::kFail;
      };
      Reduction red = Reduce(shader, scene, fails, o.reduce_budget);
      final_shader = red.shader;
      final_scene = red.scene;
      entry["reduced_instructions"] = red.instructions;
      entry["reduction_tests"] = red.tests;
    }
    if (o.out_dir.empty()) return entry;
    const std::string stem = "fuzz-" + std::to_string(c.seed) + "-" + std::to_string(c.index) +
                             "-" + profile + (tag == "mismatch" ? "" : "-" + tag);
    const std::filesystem::path dir(o.out_dir);
    Json file_scene = final_scene;
    file_scene.erase("shader_source");
    Json ordered;
    ordered["comment"] = "found by ps1x fuzz --seed " + std::to_string(c.seed) + " (case " +
                         std::to_string(c.index) + "), " + tag + " in " + profile;
    ordered["shader"] = stem + ".psh";
    ordered["precisions"] = {profile};
    for (auto it = file_scene.begin(); it != file_scene.end(); ++it) ordered[it.key()] = it.value();
    WriteFile(dir / (stem + ".psh"), final_shader);
    WriteFile(dir / (stem + ".json"), ordered.dump(2) + "\n");
    // The explanation `check` gives, on the reduced case.
    compare::CheckResult r;
    const Result<Verdict> v =
        CheckSceneText((dir / (stem + ".json")).string(), final_scene, profile, gpu, &r);
    const std::string error = v ? std::string() : v.error().message;
    std::string text = VerdictOf(v) == Verdict::kFail
                           ? compare::SummaryLine(r) + "\n" + compare::FailureText(r)
                           : "the reduced case no longer fails: " + error + "\n";
    WriteFile(dir / (stem + ".txt"), text);
    entry["files"] = {stem + ".psh", stem + ".json", stem + ".txt"};
    return entry;
  };

  auto worker = [&] {
    for (;;) {
      if (no_device) return;
      const uint64_t i = next.fetch_add(1);
      if (i >= o.count) return;
      if (o.time_limit_s > 0 && elapsed() > o.time_limit_s) {
        timed_out = true;
        return;
      }
      CaseResult& cr = results[i];
      Case c = GenerateCase(o.seed, i, o.generator);
      cr.ran = true;
      cr.version = c.version;
      if (!c.program) {
        cr.generator_bug = true;
        cr.message = "the validator rejected generated program " + std::to_string(i) + ":\n" +
                     c.shader + "\n" + c.rejection;
        log("ps1x fuzz: generator bug: " + cr.message);
        if (!o.out_dir.empty())
          WriteFile(std::filesystem::path(o.out_dir) / ("generator-bug-" + std::to_string(o.seed) +
                                                        "-" + std::to_string(i) + ".psh"),
                    c.shader + "\n; " + c.rejection);
        ++done;
        continue;
      }
      for (const ir::Instruction& in : c.program->instructions)
        cr.opcodes.push_back(
            ir::PrintInstruction(in).substr(0, ir::PrintInstruction(in).find_first_of(" _")));
      const std::string name = "fuzz-" + std::to_string(o.seed) + "-" + std::to_string(i) + ".json";
      Rng vrng(o.seed ^ (i * 0x9E3779B97F4A7C15ull) ^ 0xABCDEFull);
      const std::vector<Variant> variants = o.variants > 0
                                                ? MetamorphicVariants(*c.program, vrng, o.variants)
                                                : std::vector<Variant>{};
      for (const std::string& profile : o.profiles) {
        ProfileResult pr;
        pr.profile = profile;
        compare::CheckResult r;
        const Result<Verdict> checked = CheckSceneText(name, c.scene, profile, gpu, &r);
        const std::string error = checked ? std::string() : checked.error().message;
        pr.verdict = VerdictOf(checked);
        if (pr.verdict == Verdict::kNoDevice) {
          cr.message = error;
          no_device = true;
          return;
        }
        if (pr.verdict == Verdict::kInvalid) {
          cr.scene_error = true;
          cr.message = "case " + std::to_string(i) + " cannot run in " + profile + ": " + error;
          log("ps1x fuzz: generator bug: " + cr.message);
          cr.profiles.push_back(pr);
          continue;
        }
        if (cr.device.empty()) cr.device = r.device;
        pr.mismatched = r.diff.mismatched;
        pr.arithmetic = r.arithmetic;
        pr.filtering = r.filtering;
        pr.max_diff = r.diff.max_abs_diff_8bit;
        if (pr.verdict == Verdict::kFail) {
          log("ps1x fuzz: case " + std::to_string(i) + " (ps." + VersionName(c.version) +
              ") mismatches in " + profile + ": " + compare::SummaryLine(r));
          pr.failures.push_back(write_failure(c, "mismatch", c.shader, c.scene, profile, r));
        }
        // Metamorphic variants must give the same image (in every profile that clamps or
        // quantizes: there Store makes each rewrite exact).
        if (QuantizedProfile(profile, c.version)) {
          for (const Variant& v : variants) {
            ++pr.variants;
            Json vs = c.scene;
            vs["shader_source"] = v.shader;
            compare::CheckResult vr;
            const Verdict vv = VerdictOf(CheckSceneText(name, vs, profile, gpu, &vr));
            const bool same_reference = vv != Verdict::kInvalid &&
                                        vr.reference.rgba8 == r.reference.rgba8 &&
                                        vr.reference.discarded == r.reference.discarded;
            if (vv == Verdict::kFail || !same_reference) {
              ++pr.variant_failures;
              log("ps1x fuzz: case " + std::to_string(i) + " variant '" + v.kind + "' " +
                  (vv == Verdict::kFail ? "mismatches on the device"
                                        : "changes the reference image") +
                  " in " + profile);
              if (vv == Verdict::kFail)
                pr.failures.push_back(
                    write_failure(c, "variant-" + v.kind, v.shader, vs, profile, vr));
              else
                pr.failures.push_back(Json{{"index", c.index},
                                           {"profile", profile},
                                           {"kind", "variant-" + v.kind + "-reference"},
                                           {"variant", v.shader}});
            }
          }
        }
        cr.profiles.push_back(std::move(pr));
      }
      const uint64_t n = ++done;
      if (n % 25 == 0 || n == o.count)
        log("ps1x fuzz: " + std::to_string(n) + "/" + std::to_string(o.count) + " programs, " +
            std::to_string(int(elapsed())) + " s");
    }
  };
  const int jobs = std::clamp(o.jobs, 1, 64);
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();

  // The summary.
  Json summary;
  summary["seed"] = o.seed;
  summary["requested"] = o.count;
  std::string device;
  uint64_t ran = 0, bugs = 0, scene_errors = 0;
  std::map<std::string, Json> per_profile;
  std::map<std::string, uint64_t> versions, opcodes;
  Json failures = Json::array();
  Json bug_list = Json::array();
  for (const std::string& p : o.profiles)
    per_profile[p] =
        Json{{"checked", 0},          {"mismatched_programs", 0}, {"arithmetic_pixels", 0},
             {"filtering_pixels", 0}, {"max_diff_8bit", 0},       {"variants", 0},
             {"variant_failures", 0}};
  for (const CaseResult& cr : results) {
    if (!cr.ran) continue;
    ++ran;
    if (device.empty()) device = cr.device;
    ++versions[VersionName(cr.version)];
    for (const std::string& op : cr.opcodes) ++opcodes[op];
    if (cr.generator_bug || cr.scene_error) bug_list.push_back(cr.message);
    if (cr.generator_bug) ++bugs;
    if (cr.scene_error) ++scene_errors;
    for (const ProfileResult& pr : cr.profiles) {
      Json& s = per_profile[pr.profile];
      if (pr.verdict == Verdict::kInvalid) continue;
      s["checked"] = s["checked"].get<uint64_t>() + 1;
      if (pr.verdict == Verdict::kFail)
        s["mismatched_programs"] = s["mismatched_programs"].get<uint64_t>() + 1;
      s["arithmetic_pixels"] = s["arithmetic_pixels"].get<uint64_t>() + pr.arithmetic;
      s["filtering_pixels"] = s["filtering_pixels"].get<uint64_t>() + pr.filtering;
      s["max_diff_8bit"] = std::max(s["max_diff_8bit"].get<int>(), pr.max_diff);
      s["variants"] = s["variants"].get<uint64_t>() + uint64_t(pr.variants);
      s["variant_failures"] = s["variant_failures"].get<uint64_t>() + uint64_t(pr.variant_failures);
      for (const Json& f : pr.failures) failures.push_back(f);
    }
  }
  const double secs = elapsed();
  summary["programs"] = ran;
  summary["device"] = device;
  summary["elapsed_s"] = std::round(secs * 100) / 100;
  summary["programs_per_s"] = secs > 0 ? std::round(double(ran) / secs * 100) / 100 : 0.0;
  summary["time_limit_reached"] = bool(timed_out);
  summary["generator_bugs"] = bugs;
  summary["scene_errors"] = scene_errors;
  Json profiles = Json::object();
  uint64_t mismatched = 0, variant_failures = 0;
  for (const std::string& p : o.profiles) {
    profiles[p] = per_profile[p];
    mismatched += per_profile[p]["mismatched_programs"].get<uint64_t>();
    variant_failures += per_profile[p]["variant_failures"].get<uint64_t>();
  }
  summary["profiles"] = std::move(profiles);
  summary["mismatched"] = mismatched;
  summary["variant_failures"] = variant_failures;
  Json vj = Json::object();
  for (const auto& [v, n] : versions) vj[v] = n;
  summary["versions"] = std::move(vj);
  Json oj = Json::object();
  for (const auto& [op, n] : opcodes) oj[op] = n;
  summary["instructions"] = std::move(oj);
  summary["failures"] = std::move(failures);
  summary["generator_bug_messages"] = std::move(bug_list);
  summary["passed"] = mismatched == 0 && variant_failures == 0 && bugs == 0 && scene_errors == 0;
  if (no_device) {
    summary["error"] = "no usable Vulkan device";
    *exit_code = 4;
  } else {
    *exit_code = summary["passed"].get<bool>() ? 0 : 3;
  }
  return summary;
}

}  // namespace ps1x::fuzz
