#include "bench/pow/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace ps1x::bench {
namespace {

constexpr int kColumns = 4;
constexpr double kPanelW = 300, kPanelH = 230;  // plot area of one panel
constexpr double kLeft = 60, kTop = 110, kGapX = 40, kGapY = 70;
constexpr double kMinLog = -6, kMaxLog = 0;  // errors below 1e-6 sit on the floor
constexpr int kMaxSlots = 13;

const char* Colour(MethodKind k) {
  switch (k) {
    case MethodKind::kChapter:
      return "#1f77b4";
    case MethodKind::kSuccessive:
      return "#2ca02c";
    case MethodKind::kLut8:
      return "#ff7f0e";
    case MethodKind::kLut16:
      return "#9467bd";
    case MethodKind::kGlslPow:
      return "#000000";
  }
  return "#000000";
}

const char* Name(MethodKind k) {
  switch (k) {
    case MethodKind::kChapter:
      return "chapter max(A'x+B',0)^m";
    case MethodKind::kSuccessive:
      return "successive mul";
    case MethodKind::kLut8:
      return "LUT 8-bit";
    case MethodKind::kLut16:
      return "LUT 16-bit";
    case MethodKind::kGlslPow:
      return "GLSL pow";
  }
  return "";
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// A marker of kind `k` centred at (x, y).
std::string Marker(MethodKind k, double x, double y, bool filled) {
  const std::string fill = filled ? Colour(k) : "white";
  const std::string style =
      " fill=\"" + fill + "\" stroke=\"" + Colour(k) + "\" stroke-width=\"1.5\"/>\n";
  const double r = 4.5;
  switch (k) {
    case MethodKind::kChapter:
      return "<circle cx=\"" + Num(x) + "\" cy=\"" + Num(y) + "\" r=\"" + Num(r) + "\"" + style;
    case MethodKind::kSuccessive:
      return "<rect x=\"" + Num(x - r) + "\" y=\"" + Num(y - r) + "\" width=\"" + Num(2 * r) +
             "\" height=\"" + Num(2 * r) + "\"" + style;
    case MethodKind::kLut8:
      return "<polygon points=\"" + Num(x) + "," + Num(y - r - 1) + " " + Num(x - r - 1) + "," +
             Num(y + r) + " " + Num(x + r + 1) + "," + Num(y + r) + "\"" + style;
    case MethodKind::kLut16:
    case MethodKind::kGlslPow:
      return "<polygon points=\"" + Num(x) + "," + Num(y - r - 1) + " " + Num(x + r + 1) + "," +
             Num(y) + " " + Num(x) + "," + Num(y + r + 1) + " " + Num(x - r - 1) + "," + Num(y) +
             "\"" + style;
  }
  return "";
}

double LogOf(double e) {
  return e <= 0 ? kMinLog : std::clamp(std::log10(e), kMinLog, kMaxLog);
}

}  // namespace

bool WritePlot(const std::string& path, const std::vector<double>& exponents,
               const std::vector<PlotPoint>& points, const std::string& subtitle,
               std::string* error) {
  const int panels = int(exponents.size());
  const int rows = (panels + kColumns - 1) / kColumns;
  const double width = kLeft + kColumns * (kPanelW + kGapX);
  const double height = kTop + rows * (kPanelH + kGapY) + 10;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << Num(width) << "\" height=\""
    << Num(height) << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << Num(kLeft)
    << "\" y=\"22\" font-size=\"16\">x^n on ps.1.x: maximal "
       "|error| over [0, 1] against instruction slots</text>\n";
  s << "<text x=\"" << Num(kLeft)
    << "\" y=\"40\" fill=\"#555\">filled: fixed8 on the "
       "reference interpreter (x = c/255, 256 codes); hollow: ideal math (double, dense); "
       "errors below 1e-6 drawn at 1e-6; dashed: half an 8-bit step (0.5/255). "
    << subtitle << "</text>\n";
  // Legend.
  double lx = kLeft;
  for (MethodKind k :
       {MethodKind::kChapter, MethodKind::kSuccessive, MethodKind::kLut8, MethodKind::kLut16}) {
    s << Marker(k, lx + 5, 62, true);
    s << "<text x=\"" << Num(lx + 15) << "\" y=\"66\">" << Name(k) << "</text>\n";
    lx += 200;
  }
  s << "<text x=\"" << Num(lx)
    << "\" y=\"66\" fill=\"#555\">chapter points are labelled with "
       "m</text>\n";

  for (int p = 0; p < panels; ++p) {
    const double n = exponents[size_t(p)];
    const double x0 = kLeft + (p % kColumns) * (kPanelW + kGapX);
    const double y0 = kTop + (p / kColumns) * (kPanelH + kGapY);
    auto px = [&](double slots) { return x0 + (slots + 0.5) / (kMaxSlots + 1) * kPanelW; };
    auto py = [&](double e) { return y0 + (kMaxLog - LogOf(e)) / (kMaxLog - kMinLog) * kPanelH; };
    s << "<rect x=\"" << Num(x0) << "\" y=\"" << Num(y0) << "\" width=\"" << Num(kPanelW)
      << "\" height=\"" << Num(kPanelH) << "\" fill=\"none\" stroke=\"#888\"/>\n";
    char title[64];
    std::snprintf(title, sizeof title, "n = %g", n);
    s << "<text x=\"" << Num(x0 + kPanelW / 2) << "\" y=\"" << Num(y0 - 6)
      << "\" text-anchor=\"middle\" font-size=\"13\">" << title << "</text>\n";
    for (int d = int(kMinLog); d <= int(kMaxLog); ++d) {
      const double y = py(std::pow(10.0, d));
      s << "<line x1=\"" << Num(x0) << "\" y1=\"" << Num(y) << "\" x2=\"" << Num(x0 + kPanelW)
        << "\" y2=\"" << Num(y) << "\" stroke=\"#eee\"/>\n";
      s << "<text x=\"" << Num(x0 - 4) << "\" y=\"" << Num(y + 4)
        << "\" text-anchor=\"end\" fill=\"#555\">" << (d == int(kMinLog) ? "\u2264" : "") << "1e"
        << d << "</text>\n";
    }
    for (int k = 0; k <= kMaxSlots; k += 2) {
      s << "<text x=\"" << Num(px(k)) << "\" y=\"" << Num(y0 + kPanelH + 14)
        << "\" text-anchor=\"middle\" fill=\"#555\">" << k << "</text>\n";
    }
    s << "<text x=\"" << Num(x0 + kPanelW / 2) << "\" y=\"" << Num(y0 + kPanelH + 28)
      << "\" text-anchor=\"middle\" fill=\"#555\">instruction slots</text>\n";
    const double half_lsb = py(0.5 / 255.0);
    s << "<line x1=\"" << Num(x0) << "\" y1=\"" << Num(half_lsb) << "\" x2=\"" << Num(x0 + kPanelW)
      << "\" y2=\"" << Num(half_lsb) << "\" stroke=\"#999\" stroke-dasharray=\"4,3\"/>\n";
    for (const PlotPoint& pt : points) {
      if (pt.n != n) continue;
      // The two tables share one slot count: move them apart.
      const double dx = pt.kind == MethodKind::kLut8    ? -0.2
                        : pt.kind == MethodKind::kLut16 ? 0.2
                                                        : 0;
      const double x = px(pt.slots + dx);
      s << Marker(pt.kind, x, py(pt.ideal_error), false);
      s << Marker(pt.kind, x, py(pt.fixed8_error), true);
      if (pt.kind == MethodKind::kChapter)
        s << "<text x=\"" << Num(x + 7) << "\" y=\"" << Num(py(pt.fixed8_error) - 4) << "\" fill=\""
          << Colour(pt.kind) << "\" font-size=\"10\">" << pt.m << "</text>\n";
    }
  }
  s << "</svg>\n";
  std::ofstream f(path);
  f << s.str();
  if (!f) {
    *error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace ps1x::bench
