#include "runtime/compare/report.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "runtime/scene/image_io.h"

namespace ps1x::compare {
namespace {

using Json = nlohmann::ordered_json;

Json Rgba8(const std::array<uint8_t, 4>& v) {
  return {v[0], v[1], v[2], v[3]};
}
Json Floats(const interp::Float4& v) {
  return {v[0], v[1], v[2], v[3]};
}

std::string HtmlEscape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string FormatRgba8(const std::array<uint8_t, 4>& v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%d, %d, %d, %d)", v[0], v[1], v[2], v[3]);
  return buf;
}

std::string FormatFloats(const interp::Float4& v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g, %.9g)", double(v[0]), double(v[1]),
                double(v[2]), double(v[3]));
  return buf;
}

std::string Sanitize(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_' || c == '.';
    out += ok ? c : '_';
  }
  return out;
}

std::string PixelState(bool discarded, const std::optional<float>& depth) {
  std::string s;
  if (discarded) s += " discarded";
  if (depth) {
    char buf[48];
    std::snprintf(buf, sizeof buf, " depth %.9g", double(*depth));
    s += buf;
  }
  return s;
}

}  // namespace

Json CheckToJson(const CheckResult& r) {
  Json j;
  j["scene"] = r.scene;
  j["precision"] = r.precision;
  j["device"] = r.device;
  j["shader"] = r.shader;
  j["size"] = {r.width, r.height};
  j["pixels"] = r.diff.pixels;
  j["mismatched"] = r.diff.mismatched;
  j["differing"] = r.diff.differing;
  j["max_abs_diff_8bit"] = r.diff.max_abs_diff_8bit;
  j["tolerance_8bit"] = r.tolerance_8bit;
  j["passed"] = r.passed();
  j["discard_mismatches"] = r.diff.discard_mismatches;
  j["depth_mismatches"] = r.diff.depth_mismatches;
  j["max_abs_diff_depth"] = r.diff.max_abs_diff_depth;
  Json hist = Json::object();
  for (size_t d = 0; d < r.diff.histogram.size(); ++d)
    if (r.diff.histogram[d] != 0) hist[std::to_string(d)] = r.diff.histogram[d];
  j["histogram"] = std::move(hist);
  j["classification"] = {{"arithmetic", r.arithmetic},
                         {"filtering", r.filtering},
                         {"cube_tie", r.cube_tie},
                         {"rasterization", r.rasterization_pixels},
                         {"cube_tie_pixels", r.cube_tie_pixels}};
  if (r.has_geometry)
    j["geometry"] = {{"covered", r.covered_pixels},
                     {"not_covered", r.not_covered_pixels},
                     {"coverage_differences", r.coverage_differences}};
  j["linear_filtering"] = r.linear_filtering;
  j["inputs_captured"] = r.inputs_captured;
  Json inputs = Json::array();
  for (const InputDeviation& d : r.inputs)
    inputs.push_back({{"name", d.name},
                      {"differing", d.differing},
                      {"max_abs_diff", d.max_abs_diff},
                      {"max_ulps", d.max_ulps}});
  j["inputs"] = std::move(inputs);
  if (r.first_mismatch) {
    const FirstMismatch& fm = *r.first_mismatch;
    const PixelPair& p = fm.pixel;
    Json f;
    f["pixel"] = {p.x, p.y};
    f["reference"] = Rgba8(p.reference);
    f["gpu"] = Rgba8(p.gpu);
    f["reference_rgba"] = Floats(p.reference_color);
    f["max_abs_diff_8bit"] = p.max_abs_diff_8bit;
    f["reference_discarded"] = p.reference_discarded;
    f["gpu_discarded"] = p.gpu_discarded;
    if (p.reference_depth) f["reference_depth"] = *p.reference_depth;
    if (p.gpu_depth) f["gpu_depth"] = *p.gpu_depth;
    f["kind"] = MismatchKindName(fm.kind);
    f["divergence"] = fm.divergence;
    Json trace = Json::array();
    for (const TraceLine& l : fm.reference_trace) {
      Json t = {{"index", l.index}, {"line", l.line}, {"instruction", l.instruction}};
      if (!l.destination.empty()) {
        t["dst"] = l.destination;
        t["value"] = Floats(l.value);
      }
      trace.push_back(std::move(t));
    }
    f["reference_trace"] = std::move(trace);
    if (fm.first_divergence) {
      const Divergence& d = *fm.first_divergence;
      const char* where = d.where == Divergence::Where::kInputs   ? "inputs"
                          : d.where == Divergence::Where::kOutput ? "output"
                                                                  : "instruction";
      Json fd = {{"where", where},
                 {"what", d.what},
                 {"reference", Floats(d.reference)},
                 {"gpu", Floats(d.gpu)}};
      if (d.where == Divergence::Where::kInstruction) {
        fd["index"] = d.index;
        fd["line"] = d.line;
        fd["instruction"] = d.instruction;
      }
      f["first_divergence"] = std::move(fd);
    } else {
      f["first_divergence"] = nullptr;
    }
    Json gpu_trace = Json::array();
    for (const TraceLine& l : fm.gpu_trace) {
      Json t = {{"index", l.index}, {"line", l.line}, {"instruction", l.instruction}};
      if (!l.destination.empty()) {
        t["dst"] = l.destination;
        t["value"] = Floats(l.value);
      }
      gpu_trace.push_back(std::move(t));
    }
    f["gpu_trace"] = std::move(gpu_trace);
    j["first_mismatch"] = std::move(f);
  } else {
    j["first_mismatch"] = nullptr;
  }
  j["notes"] = r.notes;
  return j;
}

std::string SummaryLine(const CheckResult& r) {
  std::ostringstream s;
  s << r.scene << ": " << r.precision << ": " << r.diff.pixels << " pixels, " << r.diff.mismatched
    << " mismatched (" << r.arithmetic << " arithmetic, " << r.filtering << " filtering";
  if (r.cube_tie) s << ", " << r.cube_tie << " cube-tie";
  s << "), max diff " << r.diff.max_abs_diff_8bit << " (tolerance " << r.tolerance_8bit << "), "
    << r.rasterization_pixels << " rasterization pixels";
  if (r.cube_tie_pixels) s << ", " << r.cube_tie_pixels << " cube-tie pixels";
  if (r.has_geometry)
    s << ", " << r.not_covered_pixels << " not covered, " << r.coverage_differences
      << " coverage differences";
  s << (r.passed() ? "" : " FAILED");
  return s.str();
}

std::string FailureText(const CheckResult& r) {
  if (!r.first_mismatch) return "";
  const FirstMismatch& fm = *r.first_mismatch;
  const PixelPair& p = fm.pixel;
  std::ostringstream s;
  s << r.scene << ": " << r.precision << ": error: pixel (" << p.x << ", " << p.y
    << ") differs: reference rgba8 " << FormatRgba8(p.reference)
    << PixelState(p.reference_discarded, p.reference_depth) << ", gpu rgba8 " << FormatRgba8(p.gpu)
    << PixelState(p.gpu_discarded, p.gpu_depth) << " (" << MismatchKindName(fm.kind) << ")\n";
  s << "  reference r0 " << FormatFloats(p.reference_color) << "\n";
  s << "  " << fm.divergence << ":\n";
  for (const TraceLine& l : fm.reference_trace) {
    s << "    ";
    if (l.line > 0) s << r.shader << ":" << l.line << ": ";
    s << l.instruction;
    if (!l.destination.empty()) s << "  ->  " << l.destination << " = " << FormatFloats(l.value);
    s << "\n";
  }
  if (!fm.gpu_trace.empty()) {
    s << "  gpu trace (the traced variant of the generated shader):\n";
    for (const TraceLine& l : fm.gpu_trace) {
      const bool first = fm.first_divergence &&
                         fm.first_divergence->where == Divergence::Where::kInstruction &&
                         fm.first_divergence->index == l.index;
      s << (first ? "  > " : "    ");
      if (l.line > 0) s << r.shader << ":" << l.line << ": ";
      s << l.instruction;
      if (!l.destination.empty()) s << "  ->  " << l.destination << " = " << FormatFloats(l.value);
      s << "\n";
    }
  }
  return s.str();
}

ReportImages ReportImageNames(const CheckResult& r, size_t index) {
  std::string stem = Sanitize(std::filesystem::path(r.scene).stem().string());
  std::string base = std::to_string(index) + "-" + stem + "-" + Sanitize(r.precision);
  return {base + "-reference.png", base + "-gpu.png", base + "-diff.png"};
}

std::string ReportHtml(const std::vector<CheckResult>& results) {
  size_t failed = 0;
  for (const CheckResult& r : results) failed += r.passed() ? 0 : 1;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<title>ps1x cross-check report</title>\n<style>\n"
    << "body { font-family: sans-serif; margin: 1em 2em; }\n"
    << "section { border-top: 1px solid #ccc; padding: 0.5em 0; }\n"
    << ".pass { color: #070; } .fail { color: #b00; }\n"
    << "figure { display: inline-block; margin: 0 1em 0 0; text-align: center; }\n"
    << "img { width: 256px; image-rendering: pixelated; border: 1px solid #888; "
    << "background: repeating-conic-gradient(#ddd 0 25%, #fff 0 50%) 0 0 / 16px 16px; }\n"
    << "table { border-collapse: collapse; } td, th { padding: 0 0.6em; text-align: left; }\n"
    << "pre { background: #f4f4f4; padding: 0.5em; overflow-x: auto; }\n"
    << "</style>\n</head>\n<body>\n<h1>ps1x cross-check report</h1>\n";
  h << "<p>" << results.size() << " checks, <span class=\"" << (failed ? "fail" : "pass") << "\">"
    << failed << " failed</span>"
    << (results.empty() ? "" : ", device " + HtmlEscape(results.front().device)) << ".</p>\n";
  h << "<p>Heat map: black equal; dark blue different within tolerance; yellow to red "
       "mismatch by 1 to 8 or more 8-bit units; magenta discarded by one execution only; cyan "
       "depth only.</p>\n";
  for (size_t i = 0; i < results.size(); ++i) {
    const CheckResult& r = results[i];
    ReportImages im = ReportImageNames(r, i);
    h << "<section>\n<h2>" << HtmlEscape(r.scene) << " &mdash; " << HtmlEscape(r.precision)
      << " <span class=\"" << (r.passed() ? "pass\">passed" : "fail\">FAILED") << "</span></h2>\n";
    h << "<figure><img src=\"" << im.reference << "\" alt=\"reference\"><figcaption>reference"
      << "</figcaption></figure>\n";
    h << "<figure><img src=\"" << im.gpu << "\" alt=\"gpu\"><figcaption>GPU</figcaption>"
      << "</figure>\n";
    h << "<figure><img src=\"" << im.diff << "\" alt=\"diff\"><figcaption>difference"
      << "</figcaption></figure>\n";
    h << "<table>\n";
    auto row = [&](const std::string& k, const std::string& v) {
      h << "<tr><th>" << HtmlEscape(k) << "</th><td>" << HtmlEscape(v) << "</td></tr>\n";
    };
    row("shader", r.shader);
    row("size", std::to_string(r.width) + " x " + std::to_string(r.height));
    row("pixels", std::to_string(r.diff.pixels));
    row("mismatched", std::to_string(r.diff.mismatched) + " (tolerance " +
                          std::to_string(r.tolerance_8bit) + ")");
    row("differing at all", std::to_string(r.diff.differing));
    row("max abs diff (8-bit)", std::to_string(r.diff.max_abs_diff_8bit));
    row("arithmetic / filtering / cube-tie", std::to_string(r.arithmetic) + " / " +
                                                 std::to_string(r.filtering) + " / " +
                                                 std::to_string(r.cube_tie));
    row("cube-tie pixels", std::to_string(r.cube_tie_pixels));
    row("discard / depth mismatches", std::to_string(r.diff.discard_mismatches) + " / " +
                                          std::to_string(r.diff.depth_mismatches));
    row("rasterization pixels", std::to_string(r.rasterization_pixels) + " (max diff " +
                                    std::to_string(r.rasterization_max_diff_8bit) + ")");
    if (r.has_geometry)
      row("mesh coverage", std::to_string(r.covered_pixels) + " covered, " +
                               std::to_string(r.not_covered_pixels) + " not covered, " +
                               std::to_string(r.coverage_differences) +
                               " differ from the reference rasterizer");
    for (const InputDeviation& d : r.inputs) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "%zu of %zu pixels differ from the gradient, max %.3g (%u ulp)", d.differing,
                    d.pixels, double(d.max_abs_diff), d.max_ulps);
      row("input " + d.name, buf);
    }
    for (const std::string& n : r.notes) row("note", n);
    h << "</table>\n";
    if (r.first_mismatch) h << "<pre>" << HtmlEscape(FailureText(r)) << "</pre>\n";
    h << "</section>\n";
  }
  h << "</body>\n</html>\n";
  return h.str();
}

bool WriteReport(const std::string& dir, const std::vector<CheckResult>& results,
                 std::string* error) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    *error = "cannot create the report folder '" + dir + "': " + ec.message();
    return false;
  }
  const std::filesystem::path root(dir);
  for (size_t i = 0; i < results.size(); ++i) {
    const CheckResult& r = results[i];
    ReportImages im = ReportImageNames(r, i);
    auto flatten = [](const interp::Output& o) {
      std::vector<uint8_t> px;
      px.reserve(o.rgba8.size() * 4);
      for (const auto& p : o.rgba8) px.insert(px.end(), p.begin(), p.end());
      return px;
    };
    const std::vector<uint8_t> ref = flatten(r.reference), gpu = flatten(r.gpu);
    const std::vector<uint8_t> heat = HeatMap(r.diff);
    const struct {
      const std::string& name;
      const std::vector<uint8_t>& px;
      int w, h;
    } files[] = {{im.reference, ref, r.reference.width, r.reference.height},
                 {im.gpu, gpu, r.gpu.width, r.gpu.height},
                 {im.diff, heat, r.diff.width, r.diff.height}};
    for (const auto& f : files) {
      if (f.w <= 0 || f.h <= 0 || f.px.size() != size_t(f.w) * size_t(f.h) * 4) continue;
      if (!scene::WriteRgba8Image((root / f.name).string(), f.w, f.h, f.px.data(), error))
        return false;
    }
  }
  std::ofstream html(root / "index.html", std::ios::binary);
  html << ReportHtml(results);
  html.close();
  if (!html) {
    *error = "cannot write '" + (root / "index.html").string() + "'";
    return false;
  }
  return true;
}

}  // namespace ps1x::compare
