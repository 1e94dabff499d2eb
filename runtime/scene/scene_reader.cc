// The typed JSON reader of the scene parser (scene_reader.h).
#include "runtime/scene/scene_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ps1x::scene::detail {

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string TypeName(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::boolean:
      return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float:
      return "a number";
    case Json::value_t::string:
      return "a string";
    case Json::value_t::array:
      return "an array";
    case Json::value_t::object:
      return "an object";
    default:
      return "a value";
  }
}

// "c3" -> 3 when the prefix matches and the number is within [0, limit).
std::optional<int> RegisterIndex(const std::string& name, char prefix, int limit) {
  if (name.size() < 2 || name[0] != prefix) return std::nullopt;
  int n = 0;
  for (size_t i = 1; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9' || (i == 1 && name[i] == '0' && name.size() > 2))
      return std::nullopt;
    n = n * 10 + (name[i] - '0');
    if (n >= limit) return std::nullopt;
  }
  return n;
}

void Reader::Error(const std::string& path, uint16_t code, const std::string& message) {
  diags_.AddError(At(path), code, (path.empty() ? "" : path + ": ") + message);
}
void Reader::Warning(const std::string& path, uint16_t code, const std::string& message) {
  diags_.AddWarning(At(path), code, (path.empty() ? "" : path + ": ") + message);
}

// Warns about keys not in `known`.
void Reader::CheckKeys(const Json& obj, const std::string& path,
                       std::initializer_list<std::string_view> known) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    if (std::find(known.begin(), known.end(), it.key()) != known.end()) continue;
    std::string list;
    for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
    Warning(Join(path, it.key()), kUnknownKey,
            "unknown key '" + it.key() + "' is ignored (known keys: " + list + ")");
  }
}

bool Reader::Object(const Json& j, const std::string& path) {
  if (j.is_object()) return true;
  Error(path, kWrongType, "expected an object, got " + TypeName(j));
  return false;
}

std::optional<double> Reader::Number(const Json& j, const std::string& path) {
  if (!j.is_number()) {
    Error(path, kWrongType, "expected a number, got " + TypeName(j));
    return std::nullopt;
  }
  double d = j.get<double>();
  if (!std::isfinite(d)) {
    Error(path, kBadValue, "expected a finite number");
    return std::nullopt;
  }
  return d;
}

// A number that is finite as a float32.
std::optional<float> Reader::Float(const Json& j, const std::string& path) {
  auto d = Number(j, path);
  if (!d) return std::nullopt;
  if (std::fabs(*d) > double(std::numeric_limits<float>::max())) {
    Error(path, kBadValue, "number is too large for a 32-bit float");
    return std::nullopt;
  }
  return float(*d);
}

std::optional<int64_t> Reader::Integer(const Json& j, const std::string& path, int64_t lo,
                                       int64_t hi) {
  if (!j.is_number_integer() &&
      !(j.is_number_float() && std::isfinite(j.get<double>()) &&
        j.get<double>() == std::floor(j.get<double>()) && std::fabs(j.get<double>()) < 1e15)) {
    Error(path, kWrongType, "expected an integer, got " + TypeName(j));
    return std::nullopt;
  }
  int64_t v = j.is_number_unsigned()
                  ? int64_t(std::min<uint64_t>(j.get<uint64_t>(), uint64_t(INT64_MAX)))
              : j.is_number_integer() ? j.get<int64_t>()
                                      : int64_t(j.get<double>());
  if (v < lo || v > hi) {
    Error(path, kBadValue,
          "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi) +
              ", got " + std::to_string(v));
    return std::nullopt;
  }
  return v;
}

std::optional<std::string> Reader::String(const Json& j, const std::string& path) {
  if (!j.is_string()) {
    Error(path, kWrongType, "expected a string, got " + TypeName(j));
    return std::nullopt;
  }
  return j.get<std::string>();
}

std::optional<bool> Reader::Bool(const Json& j, const std::string& path) {
  if (!j.is_boolean()) {
    Error(path, kWrongType, "expected true or false, got " + TypeName(j));
    return std::nullopt;
  }
  return j.get<bool>();
}

// One of `names`; returns its index.
std::optional<size_t> Reader::Choice(const Json& j, const std::string& path,
                                     std::initializer_list<std::string_view> names) {
  std::string list;
  size_t i = 0;
  for (std::string_view n : names) list += (i++ ? ", " : "") + std::string(n);
  if (!j.is_string()) {
    Error(path, kWrongType, "expected one of " + list + ", got " + TypeName(j));
    return std::nullopt;
  }
  std::string s = j.get<std::string>();
  i = 0;
  for (std::string_view n : names) {
    if (s == n) return i;
    ++i;
  }
  Error(path, kBadValue, "expected one of " + list + ", got '" + s + "'");
  return std::nullopt;
}

// A number, or one of the strings "nan", "inf", "-inf" (constants only: JSON has no such
// numbers, and D3D's clamp gives them a defined value, see semantics.h).
std::optional<float> Reader::FloatOrSpecial(const Json& j, const std::string& path) {
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    if (s == "nan") return std::numeric_limits<float>::quiet_NaN();
    if (s == "inf") return std::numeric_limits<float>::infinity();
    if (s == "-inf") return -std::numeric_limits<float>::infinity();
    Error(path, kBadValue, "expected a number, \"nan\", \"inf\" or \"-inf\", got '" + s + "'");
    return std::nullopt;
  }
  return Float(j, path);
}

// An array of `min_len`..`max_len` numbers (float32); `specials` also takes "nan", "inf"
// and "-inf".
std::optional<std::vector<float>> Reader::Floats(const Json& j, const std::string& path,
                                                 size_t min_len, size_t max_len, bool specials) {
  if (!j.is_array() || j.size() < min_len || j.size() > max_len) {
    std::string want = min_len == max_len
                           ? std::to_string(min_len)
                           : std::to_string(min_len) + " to " + std::to_string(max_len);
    Error(path, kWrongType,
          "expected an array of " + want + " numbers, got " +
              (j.is_array() ? "an array of " + std::to_string(j.size()) : TypeName(j)));
    return std::nullopt;
  }
  std::vector<float> out;
  bool ok = true;
  for (size_t i = 0; i < j.size(); ++i) {
    auto f = specials ? FloatOrSpecial(j[i], Join(path, std::to_string(i)))
                      : Float(j[i], Join(path, std::to_string(i)));
    if (f)
      out.push_back(*f);
    else
      ok = false;
  }
  if (!ok) return std::nullopt;
  return out;
}

// 1-4 numbers, the missing ones defaulting as D3D expands vertex elements: (x, 0, 0, 1).
std::optional<Vec4> Reader::Vector(const Json& j, const std::string& path, size_t min_len) {
  auto v = Floats(j, path, min_len, 4);
  if (!v) return std::nullopt;
  Vec4 out{0, 0, 0, 1};
  for (size_t i = 0; i < v->size(); ++i) out[i] = (*v)[i];
  return out;
}

// A list of profile names, from a string or an array of strings.
std::optional<std::vector<std::string>> Reader::Names(const Json& j, const std::string& path) {
  std::vector<std::string> out;
  if (j.is_string()) {
    out.push_back(j.get<std::string>());
  } else if (j.is_array() && !j.empty()) {
    for (size_t i = 0; i < j.size(); ++i) {
      auto s = String(j[i], Join(path, std::to_string(i)));
      if (!s) return std::nullopt;
      out.push_back(*s);
    }
  } else {
    Error(path, kWrongType,
          "expected a profile name or a non-empty array of names, got " + TypeName(j));
    return std::nullopt;
  }
  for (size_t i = 0; i < out.size(); ++i) {
    if (out[i].empty()) {
      Error(Join(path, std::to_string(i)), kBadValue, "a profile name cannot be empty");
      return std::nullopt;
    }
  }
  return out;
}

// JSON lets a later key silently replace an earlier one; a scene names each key once.
bool Reader::NoDuplicateKeys() {
  const std::optional<JsonLocator::Duplicate>& d = loc_.duplicate();
  if (!d) return true;
  diags_.AddError({d->offset, d->offset + 1}, kDuplicateKey,
                  "duplicate key '" + d->path + "'; each key may appear once in an object");
  return false;
}

}  // namespace ps1x::scene::detail
