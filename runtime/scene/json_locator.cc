#include "runtime/scene/json_locator.h"

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <iterator>
#include <nlohmann/json.hpp>
#include <unordered_set>
#include <vector>

namespace ps1x::scene {
namespace {

// A char iterator that stores the address of every character the lexer reads.
class TrackingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  TrackingIterator() = default;
  TrackingIterator(const char* p, const char** last_read) : p_(p), last_read_(last_read) {}

  reference operator*() const {
    *last_read_ = p_;
    return *p_;
  }
  TrackingIterator& operator++() {
    ++p_;
    return *this;
  }
  TrackingIterator operator++(int) {
    TrackingIterator t = *this;
    ++p_;
    return t;
  }
  bool operator==(const TrackingIterator& o) const { return p_ == o.p_; }
  bool operator!=(const TrackingIterator& o) const { return p_ != o.p_; }

 private:
  const char* p_ = nullptr;
  const char** last_read_ = nullptr;
};

bool IsScalarChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+';
}

// First byte of the number or literal whose last byte, or the one byte of lookahead after it,
// is at offset p.
size_t ScalarStart(std::string_view text, size_t p) {
  if (p < text.size() && !IsScalarChar(text[p]) && p > 0) --p;
  while (p > 0 && IsScalarChar(text[p - 1])) --p;
  return p;
}

class Sax : public nlohmann::json_sax<nlohmann::json> {
 public:
  Sax(std::string_view text, const char** last_read, std::unordered_map<std::string, uint32_t>* out,
      std::optional<JsonLocator::Duplicate>* duplicate)
      : text_(text), last_read_(last_read), out_(out), duplicate_(duplicate) {}

  bool null() override { return Scalar(); }
  bool boolean(bool) override { return Scalar(); }
  bool number_integer(number_integer_t) override { return Scalar(); }
  bool number_unsigned(number_unsigned_t) override { return Scalar(); }
  bool number_float(number_float_t, const string_t&) override { return Scalar(); }
  bool string(string_t&) override { return Record(StringStart()); }
  bool binary(binary_t&) override { return Scalar(); }
  bool start_object(std::size_t) override {
    Record(Cursor(), /*scalar=*/false);
    stack_.push_back({true, "", 0, {}});
    return true;
  }
  bool key(string_t& k) override {
    if (stack_.empty()) return true;
    Level& l = stack_.back();
    l.key = k;
    if (!l.keys.insert(k).second && !*duplicate_) {
      std::string path;
      for (const Level& s : stack_) {
        if (!path.empty()) path += '.';
        path += s.object ? s.key : std::to_string(s.index);
      }
      *duplicate_ = JsonLocator::Duplicate{path, uint32_t(StringStart())};
    }
    return true;
  }
  bool end_object() override { return Pop(); }
  bool start_array(std::size_t) override {
    Record(Cursor(), /*scalar=*/false);
    stack_.push_back({false, "", 0, {}});
    return true;
  }
  bool end_array() override { return Pop(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;
  }

 private:
  struct Level {
    bool object;
    std::string key;
    size_t index;
    std::unordered_set<std::string> keys;  // of an object, so far
  };

  size_t Cursor() const { return *last_read_ ? size_t(*last_read_ - text_.data()) : 0; }
  // Start of a string token whose closing quote was the last character read.
  size_t StringStart() const {
    size_t p = Cursor();
    while (p > 0) {
      --p;
      if (text_[p] == '"') {
        size_t backslashes = 0;
        while (p > backslashes && text_[p - 1 - backslashes] == '\\') ++backslashes;
        if (backslashes % 2 == 0) return p;
      }
    }
    return 0;
  }
  // Numbers are followed by one character of lookahead; literals end at their last letter.
  bool Scalar() { return Record(ScalarStart(text_, Cursor())); }
  // Containers advance their parent's index when they end (Pop), scalars at once.
  bool Record(size_t offset, bool scalar = true) {
    std::string path;
    for (const Level& l : stack_) {
      if (!path.empty()) path += '.';
      path += l.object ? l.key : std::to_string(l.index);
    }
    out_->emplace(path, uint32_t(offset));
    if (scalar && !stack_.empty() && !stack_.back().object) ++stack_.back().index;
    return true;
  }
  bool Pop() {
    stack_.pop_back();
    if (!stack_.empty() && !stack_.back().object) ++stack_.back().index;
    return true;
  }

  std::string_view text_;
  const char** last_read_;
  std::unordered_map<std::string, uint32_t>* out_;
  std::optional<JsonLocator::Duplicate>* duplicate_;
  std::vector<Level> stack_;
};

// Accepts everything and remembers where the parser gave up.
class ErrorSax : public nlohmann::json_sax<nlohmann::json> {
 public:
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception&) override {
    position_ = position;
    return false;
  }
  std::size_t position() const { return position_; }

 private:
  std::size_t position_ = 0;
};

}  // namespace

std::optional<uint32_t> FindNestingBeyond(std::string_view text, int max_depth) {
  int depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return uint32_t(i);
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::nullopt;
}

uint32_t JsonErrorOffset(std::string_view text) {
  ErrorSax sax;
  nlohmann::json::sax_parse(text.begin(), text.end(), &sax, nlohmann::json::input_format_t::json,
                            /*strict=*/true, /*ignore_comments=*/false);
  // The position is the count of bytes read, the token's last byte included (and one byte of
  // lookahead after a number); step back to the token's first byte.
  size_t p = std::min(sax.position(), text.size());
  return uint32_t(ScalarStart(text, p > 0 ? p - 1 : 0));
}

JsonLocator::JsonLocator(std::string_view text) {
  const char* last_read = nullptr;
  Sax sax(text, &last_read, &offsets_, &duplicate_);
  TrackingIterator first(text.data(), &last_read), last(text.data() + text.size(), &last_read);
  nlohmann::json::sax_parse(first, last, &sax, nlohmann::json::input_format_t::json,
                            /*strict=*/true, /*ignore_comments=*/false);
}

uint32_t JsonLocator::Find(const std::string& path) const {
  std::string p = path;
  while (true) {
    auto it = offsets_.find(p);
    if (it != offsets_.end()) return it->second;
    if (p.empty()) return 0;
    size_t dot = p.rfind('.');
    p = dot == std::string::npos ? std::string() : p.substr(0, dot);
  }
}

}  // namespace ps1x::scene
