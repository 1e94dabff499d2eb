#include "bench/gpu/shader_bench.h"

#include <algorithm>
#include <ctime>
#include <fstream>
#include <memory>
#include <thread>

#include "backend/glsl/writer.h"
#include "backend/spirv/compiler.h"
#include "frontend/frontend.h"
#include "frontend/source.h"

namespace ps1x::bench {

std::optional<ir::Program> Parse(std::string_view name, std::string_view text, std::string* error) {
  SourceFile file{std::string(name), std::string(text)};
  FrontendResult r = CompileText(file);
  if (!r.program) {
    *error = r.diagnostics.Format(file);
    return std::nullopt;
  }
  return std::move(r.program);
}

std::optional<TranslatedShader> Translate(std::string_view name, std::string_view text,
                                          std::string_view precision,
                                          const backend::SamplerVariant& variant,
                                          std::string* error, bool optimize) {
  SourceFile file{std::string(name), std::string(text)};
  FrontendResult r = CompileText(file);
  if (!r.program) {
    *error = r.diagnostics.Format(file);
    return std::nullopt;
  }
  TranslatedShader out;
  out.program = std::move(*r.program);
  Result<NumericModel> model = ResolveNumericModel(precision, out.program.version.code());
  if (!model) {
    *error = std::string(name) + ": " + model.error().message;
    return std::nullopt;
  }
  out.model = *model;
  glsl::Options options;
  options.model = out.model;
  options.variant = variant;
  options.optimize = optimize;
  Diagnostics diags;
  std::optional<glsl::Output> generated = glsl::Generate(out.program, options, diags);
  std::optional<std::vector<uint32_t>> words;
  if (generated)
    words = spirv::CompileFragment(generated->glsl, {}, diags, out.program.version_span);
  if (!words) {
    *error = diags.Format(file);
    return std::nullopt;
  }
  out.glsl = std::move(generated->glsl);
  out.reflection = std::move(generated->reflection);
  out.spirv = std::move(*words);
  return out;
}

vulkan::Context* SharedContext(std::string* error) {
  static std::unique_ptr<vulkan::Context> context;
  static std::string failure;
  if (!context && failure.empty()) {
    auto created = vulkan::Context::Create({});
    if (created)
      context = std::move(created.value());
    else
      failure = created.error().message;
  }
  if (!context) *error = failure;
  return context.get();
}

bool TimeDraw(vulkan::DrawRequest request, uint32_t repeat, std::vector<double>* samples_ms,
              std::string* source, std::string* error) {
  vulkan::Context* ctx = SharedContext(error);
  if (ctx == nullptr) return false;
  request.repeat = repeat;
  auto r = vulkan::Draw(*ctx, request);
  if (!r) {
    *error = r.error().message;
    return false;
  }
  if (!r->timing) {
    *error = "the draw returned no timing";
    return false;
  }
  samples_ms->insert(samples_ms->end(), r->timing->samples_ms.begin(), r->timing->samples_ms.end());
  *source = r->timing->source;
  return true;
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string DeviceDescription(const vulkan::Context& context) {
  const vulkan::DeviceInfo& info = context.info();
  std::string s = info.name;
  if (!info.driver_info.empty()) s += " (" + info.driver_info + ")";
  if (!info.driver_name.empty()) s += ", driver " + info.driver_name;
  return s;
}

std::string HostDescription() {
  std::string model = "unknown CPU";
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      size_t colon = line.find(':');
      if (colon != std::string::npos) model = line.substr(colon + 2);
      break;
    }
  }
  std::string s =
      model + ", " + std::to_string(std::thread::hardware_concurrency()) + " logical cores";
  std::ifstream loadavg("/proc/loadavg");
  std::string load;
  if (loadavg >> load) s += ", load average " + load + " at start";
  return s;
}

std::string UtcNow() {
  std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
  return buf;
}

}  // namespace ps1x::bench
