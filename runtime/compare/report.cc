#include "runtime/compare/report.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "runtime/io/file_io.h"
#include "runtime/scene/image_io.h"

namespace ps1x::compare {
namespace {

using Json = nlohmann::ordered_json;

Json Rgba8(const std::array<uint8_t, 4>& v) {
  return {v[0], v[1], v[2], v[3]};
}
Json Floats(const tex::Float4& v) {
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

std::string FormatFloats(const tex::Float4& v) {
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
  return {base + "-reference.png", base + "-gpu.png", base + "-diff.png",
          base + "-reference-alpha.png", base + "-gpu-alpha.png"};
}

namespace {

// Frames of more pixels than this are shown without the per-pixel inspector's data.
constexpr size_t kMaxInspectedPixels = size_t(1) << 20;

std::string Base64(const std::vector<uint8_t>& bytes) {
  static const char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t v = uint32_t(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= uint32_t(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) v |= bytes[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[v & 63] : '=';
  }
  return out;
}

std::vector<uint8_t> Flatten(const interp::Output& o) {
  std::vector<uint8_t> px;
  px.reserve(o.rgba8.size() * 4);
  for (const auto& p : o.rgba8) px.insert(px.end(), p.begin(), p.end());
  return px;
}

// A JSON string inside a <script> element: "</" must not end the element.
std::string ScriptJson(const Json& j) {
  std::string s = j.dump(-1, ' ', false, Json::error_handler_t::replace);
  for (size_t at; (at = s.find("</")) != std::string::npos;) s.replace(at, 2, "<\\/");
  return s;
}

// The inspector's data for one check: both frames' codes and a per-pixel state byte
// (1 mismatch, 2 arithmetic, 4 filtering, 8 discarded by one side only, 16 not covered).
Json InspectorData(const CheckResult& r) {
  Json j;
  j["width"] = r.width;
  j["height"] = r.height;
  const size_t pixels = size_t(r.width) * size_t(r.height);
  const bool complete = pixels > 0 && pixels <= kMaxInspectedPixels &&
                        r.reference.rgba8.size() == pixels && r.gpu.rgba8.size() == pixels;
  j["complete"] = complete;
  if (!complete) return j;
  j["reference"] = Base64(Flatten(r.reference));
  j["gpu"] = Base64(Flatten(r.gpu));
  std::vector<uint8_t> state(pixels, 0);
  for (size_t p = 0; p < pixels; ++p) {
    if (p < r.diff.mismatch_mask.size() && r.diff.mismatch_mask[p]) {
      state[p] |= 1;
      if (p < r.kinds.size()) state[p] |= r.kinds[p] == MismatchKind::kFiltering ? 4 : 2;
    }
    if (p < r.diff.discard_mask.size() && r.diff.discard_mask[p]) state[p] |= 8;
  }
  j["state"] = Base64(state);
  j["tolerance"] = r.tolerance_8bit;
  if (r.first_mismatch) {
    j["first"] = {{"x", r.first_mismatch->pixel.x},
                  {"y", r.first_mismatch->pixel.y},
                  {"text", FailureText(r)}};
  }
  return j;
}

constexpr char kInspectorScript[] = R"JS(
(function () {
  'use strict';
  function decode(b64) {
    var s = atob(b64), a = new Uint8Array(s.length);
    for (var i = 0; i < s.length; ++i) a[i] = s.charCodeAt(i);
    return a;
  }
  var explain = {
    2: 'arithmetic: on identical inputs the two executions computed the shader\'s ps.1.x arithmetic differently',
    4: 'filtering: the pixel matches with llvmpipe-style 8-bit filter weights or with point sampling, so the difference lies in the texture unit\'s filter arithmetic'
  };
  document.querySelectorAll('section.check').forEach(function (section) {
    var data = JSON.parse(section.querySelector('script.pixels').textContent);
    var panel = section.querySelector('.inspector');
    if (!data.complete) {
      panel.textContent = 'The per-pixel inspector is not available for frames of more than 1048576 pixels.';
      return;
    }
    var ref = decode(data.reference), gpu = decode(data.gpu), state = decode(data.state);
    var pinned = false;
    function codes(a, p) { return '(' + [a[4 * p], a[4 * p + 1], a[4 * p + 2], a[4 * p + 3]].join(', ') + ')'; }
    function show(x, y) {
      var p = y * data.width + x, st = state[p], diff = 0;
      for (var c = 0; c < 4; ++c) diff = Math.max(diff, Math.abs(ref[4 * p + c] - gpu[4 * p + c]));
      var lines = ['pixel (' + x + ', ' + y + ')' + (pinned ? ' (pinned; click again to release)' : ''),
                   'reference rgba8 ' + codes(ref, p), 'gpu       rgba8 ' + codes(gpu, p),
                   'largest channel difference ' + diff + ' (tolerance ' + data.tolerance + ')'];
      if (st & 8) lines.push('discarded by one execution only');
      if (st & 1) {
        lines.push('MISMATCH, ' + (explain[st & 6] || 'unclassified'));
        if (data.first && data.first.x === x && data.first.y === y) lines.push('', data.first.text);
        else if (data.first) lines.push('(the first mismatch, pixel (' + data.first.x + ', ' + data.first.y + '), is traced instruction by instruction below)');
      } else {
        lines.push(diff ? 'within tolerance' : 'equal');
      }
      panel.textContent = lines.join('\n');
    }
    function locate(ev) {
      var img = ev.currentTarget, rect = img.getBoundingClientRect();
      var x = Math.floor((ev.clientX - rect.left) / rect.width * data.width);
      var y = Math.floor((ev.clientY - rect.top) / rect.height * data.height);
      return [Math.min(Math.max(x, 0), data.width - 1), Math.min(Math.max(y, 0), data.height - 1)];
    }
    section.querySelectorAll('img.frame').forEach(function (img) {
      img.addEventListener('mousemove', function (ev) { if (!pinned) { var q = locate(ev); show(q[0], q[1]); } });
      img.addEventListener('click', function (ev) { pinned = !pinned; var q = locate(ev); show(q[0], q[1]); });
    });
    show(data.first ? data.first.x : 0, data.first ? data.first.y : 0);
  });
  document.body.setAttribute('data-inspector', 'ready');
})();
)JS";

}  // namespace

std::string ReportHtml(const std::vector<CheckResult>& results) {
  size_t failed = 0;
  for (const CheckResult& r : results) failed += r.passed() ? 0 : 1;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<meta name=\"generator\" content=\"ps1x\">\n"
    << "<title>ps1x cross-check report</title>\n"
    // Script errors are recorded on the page itself (data-script-errors on <html>), so a
    // headless browser's DOM shows whether the page ran cleanly.
    << "<script>window.addEventListener('error', function (e) { var d = "
       "document.documentElement; d.setAttribute('data-script-errors', "
       "(d.getAttribute('data-script-errors') || '') + (e.message || 'resource failed: ' + "
       "(e.target && e.target.src)) + '; '); }, true);</script>\n<style>\n"
    << "body { font-family: sans-serif; margin: 1em 2em; }\n"
    << "section { border-top: 1px solid #ccc; padding: 0.5em 0; }\n"
    << ".pass { color: #070; } .fail { color: #b00; }\n"
    << "figure { display: inline-block; margin: 0 1em 0 0; text-align: center; "
    << "vertical-align: top; }\n"
    << "img { width: 256px; image-rendering: pixelated; border: 1px solid #888; "
    << "cursor: crosshair; }\n"
    << "table { border-collapse: collapse; } td, th { padding: 0 0.6em; text-align: left; }\n"
    << "table.summary td, table.summary th { border-bottom: 1px solid #ddd; }\n"
    << "pre { background: #f4f4f4; padding: 0.5em; overflow-x: auto; }\n"
    << "pre.inspector { min-height: 6em; }\n"
    << "</style>\n</head>\n<body>\n<h1>ps1x cross-check report</h1>\n";
  h << "<p>" << results.size() << " checks, <span class=\"" << (failed ? "fail" : "pass") << "\">"
    << failed << " failed</span>"
    << (results.empty() ? "" : ", device " + HtmlEscape(results.front().device)) << ".</p>\n";
  // The summary first: one row per check, linking to its section.
  h << "<table class=\"summary\">\n<tr><th>#</th><th>scene</th><th>profile</th><th>pixels</th>"
    << "<th>mismatched</th><th>max diff</th><th>result</th></tr>\n";
  for (size_t i = 0; i < results.size(); ++i) {
    const CheckResult& r = results[i];
    h << "<tr><td>" << i << "</td><td><a href=\"#check-" << i << "\">" << HtmlEscape(r.scene)
      << "</a></td><td>" << HtmlEscape(r.precision) << "</td><td>" << r.diff.pixels << "</td><td>"
      << r.diff.mismatched << "</td><td>" << r.diff.max_abs_diff_8bit << "</td><td class=\""
      << (r.passed() ? "pass\">passed" : "fail\">FAILED") << "</td></tr>\n";
  }
  h << "</table>\n";
  h << "<p>Colour is shown opaque and alpha as its own grey image. Hover over an image to see "
       "both executions' values at that pixel; click to pin it. Heat map: black equal; dark "
       "blue different within tolerance; yellow to red mismatch by 1 to 8 or more 8-bit units; "
       "magenta discarded by one execution only; cyan depth only.</p>\n";
  for (size_t i = 0; i < results.size(); ++i) {
    const CheckResult& r = results[i];
    ReportImages im = ReportImageNames(r, i);
    h << "<section class=\"check\" id=\"check-" << i << "\">\n<h2>" << HtmlEscape(r.scene)
      << " &mdash; " << HtmlEscape(r.precision) << " <span class=\""
      << (r.passed() ? "pass\">passed" : "fail\">FAILED") << "</span></h2>\n";
    auto figure = [&](const std::string& src, const std::string& caption) {
      h << "<figure><img class=\"frame\" src=\"" << src << "\" alt=\"" << caption
        << "\"><figcaption>" << caption << "</figcaption></figure>\n";
    };
    figure(im.reference, "reference");
    figure(im.gpu, "GPU");
    figure(im.diff, "difference");
    figure(im.reference_alpha, "reference alpha");
    figure(im.gpu_alpha, "GPU alpha");
    h << "<pre class=\"inspector\"></pre>\n";
    h << "<script type=\"application/json\" class=\"pixels\">" << ScriptJson(InspectorData(r))
      << "</script>\n";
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
  h << "<script>" << kInspectorScript << "</script>\n";
  h << "</body>\n</html>\n";
  return h.str();
}

namespace {

namespace fs = std::filesystem;

// Whether `dir` holds a ps1x report: an index.html that ps1x wrote.
bool HoldsReport(const fs::path& dir) {
  std::ifstream in(dir / "index.html", std::ios::binary);
  if (!in) return false;
  std::string head(4096, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(size_t(in.gcount()));
  return head.find("<title>ps1x cross-check report</title>") != std::string::npos;
}

// Writes one check's images into `root`.
Status WriteCheckImages(const fs::path& root, const CheckResult& r, size_t index) {
  ReportImages im = ReportImageNames(r, index);
  auto write_frame = [&](const interp::Output& o, const std::string& colour,
                         const std::string& alpha) -> Status {
    if (o.width <= 0 || o.height <= 0 || o.rgba8.size() != size_t(o.width) * size_t(o.height))
      return {};
    std::vector<uint8_t> px;
    px.reserve(o.rgba8.size() * 4);
    for (const auto& p : o.rgba8) px.insert(px.end(), p.begin(), p.end());
    std::vector<uint8_t> rgb, a;
    scene::SplitAlpha(px.data(), o.rgba8.size(), &rgb, &a);
    if (Status written =
            scene::WriteImage8((root / colour).string(), o.width, o.height, 3, rgb.data());
        !written)
      return written;
    return scene::WriteImage8((root / alpha).string(), o.width, o.height, 1, a.data());
  };
  if (Status written = write_frame(r.reference, im.reference, im.reference_alpha); !written)
    return written;
  if (Status written = write_frame(r.gpu, im.gpu, im.gpu_alpha); !written) return written;
  const std::vector<uint8_t> heat = HeatMap(r.diff);
  if (r.diff.width > 0 && r.diff.height > 0 &&
      heat.size() == size_t(r.diff.width) * size_t(r.diff.height) * 4) {
    std::vector<uint8_t> rgb, a;
    scene::SplitAlpha(heat.data(), heat.size() / 4, &rgb, &a);
    return scene::WriteImage8((root / im.diff).string(), r.diff.width, r.diff.height, 3,
                              rgb.data());
  }
  return {};
}

}  // namespace

Status CheckReportFolder(const std::string& dir, const ReportWriteOptions& options) {
  const std::string shown = io::ShowPath(dir);
  if (dir.empty() || dir.find('\0') != std::string::npos)
    return Error{ErrorKind::kIo, "cannot write the report folder '" + shown + "': invalid path"};
  std::error_code ec;
  fs::file_status st = fs::status(dir, ec);
  if (!fs::exists(st)) return {};
  if (!fs::is_directory(st)) {
    return Error{ErrorKind::kIo,
                 "cannot write the report folder '" + shown + "': a file of that name exists"};
  }
  if (fs::is_empty(dir, ec) && !ec) return {};
  if (HoldsReport(dir)) {
    if (options.replace) return {};
    return Error{ErrorKind::kInvalidInput,
                 "the report folder '" + shown +
                     "' holds an earlier report; pass --replace to replace it, or choose "
                     "another folder"};
  }
  return Error{ErrorKind::kInvalidInput,
               "the report folder '" + shown +
                   "' is not empty and holds no ps1x report; choose a new or empty folder"};
}

Status WriteReport(const std::string& dir, const std::vector<CheckResult>& results) {
  return WriteReport(dir, results, ReportWriteOptions{});
}

Status WriteReport(const std::string& dir, const std::vector<CheckResult>& results,
                   const ReportWriteOptions& options) {
  if (Status usable = CheckReportFolder(dir, options); !usable) return usable;
  const std::string shown = io::ShowPath(dir);
  fs::path target = fs::path(dir).lexically_normal();
  if (target.filename().empty()) target = target.parent_path();  // "out/" -> "out"
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (Status created = io::CreateFolder(parent.string()); !created) return created;

  // The report is built in a folder of its own beside the target...
  std::string tmpl = (parent / ("." + target.filename().string() + ".tmpXXXXXX")).string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  if (!::mkdtemp(buf.data())) {
    return Error{ErrorKind::kIo,
                 "cannot write the report folder '" + shown + "': " + std::strerror(errno)};
  }
  const fs::path work(buf.data());
  auto abandon = [&](Error error) {
    std::error_code ignored;
    fs::remove_all(work, ignored);
    // A message about a file being built names it where it was meant to go.
    const std::string prefix = work.string() + "/";
    for (size_t at; (at = error.message.find(prefix)) != std::string::npos;)
      error.message.replace(at, prefix.size(), io::ShowPath(target.string()) + "/");
    return error;
  };
  ::chmod(
      work.c_str(), 0777 & ~[] {
        mode_t m = ::umask(0);
        ::umask(m);
        return m;
      }());
  for (size_t i = 0; i < results.size(); ++i)
    if (Status written = WriteCheckImages(work, results[i], i); !written)
      return abandon(written.error());
  if (Status written = io::WriteFileAtomic((work / "index.html").string(), ReportHtml(results));
      !written)
    return abandon(written.error());

  // ...and moved into place whole: onto a missing or empty folder by rename, over an earlier
  // report by exchanging the two folders and removing the old one.
  if (::rename(work.c_str(), target.c_str()) == 0) return {};
  int err = errno;
  if ((err == ENOTEMPTY || err == EEXIST) && options.replace && HoldsReport(target)) {
    if (::renameat2(AT_FDCWD, work.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
      std::error_code ignored;
      fs::remove_all(work, ignored);  // now the earlier report
      return {};
    }
    err = errno;
    if (err == EINVAL || err == ENOSYS) {
      // A file system without exchange: the earlier report is moved aside first.
      std::string old_tmpl = (parent / ("." + target.filename().string() + ".oldXXXXXX")).string();
      std::vector<char> old(old_tmpl.begin(), old_tmpl.end());
      old.push_back('\0');
      if (::mkdtemp(old.data()) && ::rename(target.c_str(), old.data()) == 0) {
        if (::rename(work.c_str(), target.c_str()) == 0) {
          std::error_code ignored;
          fs::remove_all(old.data(), ignored);
          return {};
        }
        err = errno;
        ::rename(old.data(), target.c_str());  // put the earlier report back
      } else {
        err = errno;
      }
      ::rmdir(old.data());
    }
  }
  if (err == ENOTEMPTY || err == EEXIST)
    return abandon(Error{ErrorKind::kIo, "the report folder '" + shown +
                                             "' was filled by another program while this "
                                             "report was written; nothing was replaced"});
  return abandon(Error{ErrorKind::kIo,
                       "cannot write the report folder '" + shown + "': " + std::strerror(err)});
}

}  // namespace ps1x::compare
