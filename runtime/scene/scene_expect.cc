// expect[i] of a scene file: what one pixel of the result must be.
#include <string>

#include "runtime/scene/scene_reader.h"

namespace ps1x::scene::detail {

std::optional<Expect> ParseExpect(Reader& r, const Json& j, const std::string& path, int width,
                                  int height) {
  if (!r.Object(j, path)) return std::nullopt;
  r.CheckKeys(j, path,
              {"pixel", "rgba8", "tolerance", "depth", "depth_tolerance", "discarded", "covered",
               "precision", "comment"});
  Expect e;
  bool ok = true;
  if (!j.contains("pixel")) {
    r.Error(path, kMissingKey, "missing key 'pixel' ([x, y], 0-based from the top left)");
    return std::nullopt;
  }
  {
    const Json& p = j["pixel"];
    const std::string pp = Join(path, "pixel");
    if (!p.is_array() || p.size() != 2) {
      r.Error(pp, kWrongType, "expected [x, y], got " + TypeName(p));
      ok = false;
    } else {
      auto x = r.Integer(p[0], Join(pp, "0"), 0, width - 1);
      auto y = r.Integer(p[1], Join(pp, "1"), 0, height - 1);
      if (x && y)
        e.pixel = {int(*x), int(*y)};
      else
        ok = false;
    }
  }
  if (j.contains("rgba8")) {
    const Json& c = j["rgba8"];
    const std::string cp = Join(path, "rgba8");
    if (!c.is_array() || c.size() != 4) {
      r.Error(cp, kWrongType, "expected an array of 4 codes (0 to 255, or null to skip a channel)");
      ok = false;
    } else {
      e.has_rgba8 = true;
      for (int i = 0; i < 4; ++i) {
        if (c[i].is_null()) continue;
        auto v = r.Integer(c[i], Join(cp, std::to_string(i)), 0, 255);
        if (v)
          e.rgba8[i] = int(*v);
        else
          ok = false;
      }
    }
  }
  if (j.contains("tolerance")) {
    auto v = r.Integer(j["tolerance"], Join(path, "tolerance"), 0, 255);
    if (v)
      e.tolerance = int(*v);
    else
      ok = false;
  }
  if (j.contains("depth")) {
    auto v = r.Float(j["depth"], Join(path, "depth"));
    if (v)
      e.depth = *v;
    else
      ok = false;
  }
  if (j.contains("depth_tolerance")) {
    auto v = r.Float(j["depth_tolerance"], Join(path, "depth_tolerance"));
    if (v && *v >= 0)
      e.depth_tolerance = *v;
    else {
      if (v)
        r.Error(Join(path, "depth_tolerance"), kBadValue, "the tolerance must not be negative");
      ok = false;
    }
  }
  if (j.contains("discarded")) {
    auto v = r.Bool(j["discarded"], Join(path, "discarded"));
    if (v)
      e.discarded = *v;
    else
      ok = false;
  }
  if (j.contains("covered")) {
    auto v = r.Bool(j["covered"], Join(path, "covered"));
    if (v)
      e.covered = *v;
    else
      ok = false;
  }
  if (j.contains("precision")) {
    auto v = r.Names(j["precision"], Join(path, "precision"));
    if (v)
      e.precisions = *v;
    else
      ok = false;
  }
  if (j.contains("comment") && j["comment"].is_string())
    e.comment = j["comment"].get<std::string>();
  if (ok && !e.has_rgba8 && !e.depth && !e.discarded && !e.covered) {
    r.Error(path, kMissingKey,
            "an expectation needs at least one of rgba8, depth, discarded or covered");
    ok = false;
  }
  if (!ok) return std::nullopt;
  return e;
}

}  // namespace ps1x::scene::detail
