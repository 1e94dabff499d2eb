#include "frontend/bytecode/input.h"

#include <cctype>

#include "frontend/bytecode/codes.h"

namespace ps1x::bytecode {
namespace {

namespace bc = ::ps1x::bytecode_codes;

bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// Index of the first byte after white space and C/C++ comments at or after `i`.
size_t SkipBlank(std::string_view s, size_t i) {
  while (i < s.size()) {
    if (IsSpace(s[i])) {
      ++i;
    } else if (s.compare(i, 2, "//") == 0) {
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (s.compare(i, 2, "/*") == 0) {
      size_t end = s.find("*/", i + 2);
      i = end == std::string_view::npos ? s.size() : end + 2;
    } else {
      break;
    }
  }
  return i;
}

int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::string_view InputFormatName(InputFormat format) {
  switch (format) {
    case InputFormat::kAuto:
      return "auto";
    case InputFormat::kText:
      return "text";
    case InputFormat::kBytecode:
      return "bytecode";
    case InputFormat::kHex:
      return "hex";
  }
  return "auto";
}

std::optional<InputFormat> ParseInputFormat(std::string_view name) {
  for (InputFormat f : {InputFormat::kText, InputFormat::kBytecode, InputFormat::kHex})
    if (name == InputFormatName(f)) return f;
  return std::nullopt;
}

InputFormat DetectInputFormat(std::string_view bytes) {
  if (bytes.size() >= 4) {
    const uint32_t hi =
        static_cast<unsigned char>(bytes[3]) << 8 | static_cast<unsigned char>(bytes[2]);
    // 0xFFFF: pixel shader, 0xFFFE: vertex shader (the major version byte then is 1..3, so
    // text, which never starts with bytes 0x01-0x03, is not mistaken for it).
    const unsigned major = static_cast<unsigned char>(bytes[1]);
    if ((hi == 0xFFFF || hi == 0xFFFE) && major >= 1 && major <= 3) return InputFormat::kBytecode;
  }
  auto is_hex_start = [&](size_t at) {
    return at < bytes.size() &&
           (bytes.compare(at, 2, "0x") == 0 || bytes.compare(at, 2, "0X") == 0);
  };
  size_t i = SkipBlank(bytes, 0);
  if (i < bytes.size() && (bytes[i] == '{' || is_hex_start(i))) return InputFormat::kHex;
  // Text starts with its version line (`ps.1.1`, `ps_1_4`; `vs.` to be named as such).
  if (i + 3 <= bytes.size() &&
      (bytes[i] == 'p' || bytes[i] == 'P' || bytes[i] == 'v' || bytes[i] == 'V') &&
      (bytes[i + 1] == 's' || bytes[i + 1] == 'S') && (bytes[i + 2] == '.' || bytes[i + 2] == '_'))
    return InputFormat::kText;
  // A C declaration (`static const DWORD ps[] = { 0xffff0101, ...`).
  const size_t brace = bytes.find('{', i);
  if (brace != std::string_view::npos && is_hex_start(SkipBlank(bytes, brace + 1)))
    return InputFormat::kHex;
  return InputFormat::kText;
}

std::vector<uint32_t> ParseHexList(const SourceFile& file, Diagnostics& diags) {
  std::string_view s = file.text();
  std::vector<uint32_t> out;
  size_t i = SkipBlank(s, 0);
  // Anything before a '{' (a declaration) is not part of the list.
  if (i < s.size() && s[i] != '{' && s.compare(i, 2, "0x") != 0 && s.compare(i, 2, "0X") != 0) {
    size_t brace = s.find('{', i);
    if (brace != std::string_view::npos) i = brace;
  }
  bool in_braces = false, closed = false, need_separator = false;
  auto error = [&](size_t at, size_t len, std::string message) {
    diags.AddError({uint32_t(at), uint32_t(std::min(s.size(), at + len))}, bc::kHexSyntax,
                   std::move(message));
  };
  while (true) {
    i = SkipBlank(s, i);
    if (i >= s.size()) break;
    const char c = s[i];
    if (closed) {
      if (c == ';') {
        ++i;
        continue;
      }
      error(i, 1, "unexpected text after the closing '}' of the token list");
      break;
    }
    if (c == '{' && !in_braces && out.empty()) {
      in_braces = true;
      ++i;
      continue;
    }
    if (c == '}' && in_braces) {
      closed = true;
      ++i;
      continue;
    }
    if (c == ',') {
      if (!need_separator) {
        error(i, 1, "a ',' without a number before it");
        break;
      }
      need_separator = false;
      ++i;
      continue;
    }
    if (s.compare(i, 2, "0x") == 0 || s.compare(i, 2, "0X") == 0) {
      const size_t begin = i;
      i += 2;
      uint64_t v = 0;
      size_t digits = 0;
      while (i < s.size() && HexDigit(s[i]) >= 0) {
        v = (v << 4) | uint64_t(HexDigit(s[i]));
        ++i;
        if (++digits > 8) break;
      }
      while (i < s.size() && (s[i] == 'u' || s[i] == 'U' || s[i] == 'l' || s[i] == 'L')) ++i;
      if (digits == 0 || digits > 8 ||
          (i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_'))) {
        size_t end = i;
        while (end < s.size() &&
               (std::isalnum(static_cast<unsigned char>(s[end])) || s[end] == '_'))
          ++end;
        error(begin, end - begin,
              "'" + std::string(s.substr(begin, std::min<size_t>(end - begin, 40))) +
                  "' is not a 32-bit hex number (0x followed by 1 to 8 hex digits)");
        break;
      }
      out.push_back(uint32_t(v));
      need_separator = true;
      continue;
    }
    size_t end = i + 1;
    while (end < s.size() && !IsSpace(s[end]) && s[end] != ',' && end - i < 40) ++end;
    error(i, end - i,
          "expected a 32-bit hex number such as 0xffff0101, found '" +
              std::string(s.substr(i, end - i)) + "'");
    break;
  }
  if (!diags.HasErrors() && in_braces && !closed)
    error(s.size(), 0, "the token list has no closing '}'");
  if (!diags.HasErrors() && out.empty()) error(0, 1, "the hex token list holds no numbers");
  return out;
}

CompiledInput CompileInput(std::string name, std::string bytes, InputFormat format,
                           const FrontendOptions& options) {
  CompiledInput out;
  if (format == InputFormat::kAuto) format = DetectInputFormat(bytes);
  out.format = format;
  switch (format) {
    case InputFormat::kAuto:
    case InputFormat::kText: {
      auto file = std::make_shared<SourceFile>(std::move(name), std::move(bytes));
      FrontendResult r = CompileText(*file, options);
      out.program = std::move(r.program);
      out.diagnostics = std::move(r.diagnostics);
      // Spans refer to the preprocessed text when the preprocessor ran.
      out.file = r.preprocessed ? r.preprocessed : file;
      return out;
    }
    case InputFormat::kBytecode: {
      ReadResult r = ReadBytes(std::move(name), bytes, options);
      out.program = std::move(r.program);
      out.diagnostics = std::move(r.diagnostics);
      out.file = r.listing;
      out.comments = std::move(r.comments);
      return out;
    }
    case InputFormat::kHex: {
      auto file = std::make_shared<SourceFile>(name, std::move(bytes));
      Diagnostics diags;
      std::vector<uint32_t> tokens = ParseHexList(*file, diags);
      if (diags.HasErrors()) {
        out.diagnostics = std::move(diags);
        out.file = file;
        return out;
      }
      ReadResult r = Read(std::move(name), tokens, options);
      out.program = std::move(r.program);
      out.diagnostics = std::move(r.diagnostics);
      out.file = r.listing;
      out.comments = std::move(r.comments);
      return out;
    }
  }
  return out;
}

}  // namespace ps1x::bytecode
