#include "frontend/diagnostics.h"

#include <algorithm>
#include <cstdio>

namespace ps1x {
namespace {

const char* SeverityName(Severity s) {
  switch (s) {
    case Severity::kError:
      return "error";
    case Severity::kWarning:
      return "warning";
    case Severity::kNote:
      return "note";
  }
  return "error";
}

// Replaces bytes that would garble a terminal (control characters, NUL) by '?'.
std::string Printable(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    auto u = static_cast<unsigned char>(c);
    out += (u < 0x20 && c != '\t') || u == 0x7f ? '?' : c;
  }
  return out;
}

void FormatAt(std::string& out, const SourceFile& file, uint32_t begin, uint32_t len, Severity sev,
              const std::string& message, const std::string& code) {
  LineCol lc = file.Locate(begin);
  // A token stream's listing is located by the byte offset of the token a line shows.
  std::string gutter = std::to_string(lc.line);
  std::string where = gutter + ":" + std::to_string(lc.column);
  if (file.IsListing()) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "+0x%04x", unsigned(file.StreamOffset(lc.line)));
    where = gutter = buf;
  }
  out += file.name() + ":" + where + ": " + SeverityName(sev) + ": " + message;
  if (!code.empty()) out += " [" + code + "]";
  out += "\n";
  std::string_view line = file.Line(lc.line);
  if (line.size() > 400) return;  // do not echo huge lines
  out += " " + gutter + " | " + Printable(line) + "\n";
  out += " " + std::string(gutter.size(), ' ') + " | ";
  for (uint32_t i = 1; i < lc.column && i <= line.size(); ++i)
    out += line[i - 1] == '\t' ? '\t' : ' ';
  out += '^';
  uint32_t room = lc.column <= line.size() ? uint32_t(line.size()) - (lc.column - 1) : 1;
  len = std::min(len, room);
  if (len > 1) out += std::string(len - 1, '~');
  out += "\n";
}

// A span of `file` printed at the place it was written (through the preprocessor's map), then
// one note for each #include that brought that place in.
void FormatOne(std::string& out, const SourceFile& file, Severity sev, Span span,
               const std::string& message, const std::string& code) {
  SourceOrigin begin = file.Origin(span.begin);
  uint32_t len = 1;
  if (span.end > span.begin) {
    SourceOrigin end = file.Origin(span.end);
    len = end.file == begin.file && end.offset > begin.offset ? end.offset - begin.offset : 1;
  }
  FormatAt(out, *begin.file, begin.offset, len, sev, message, code);
  for (const SourceOrigin& from : file.IncludedFrom(begin))
    FormatAt(out, *from.file, from.offset, 1, Severity::kNote, "in the file included from here",
             "");
}

}  // namespace

std::string CodeName(const Diagnostic& d) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%c%04u", d.severity == Severity::kWarning ? 'W' : 'E',
                unsigned(d.code));
  return buf;
}

Diagnostic& Diagnostics::AddError(Span span, uint16_t code, std::string message) {
  if (error_count_ >= max_errors_) {
    overflow_ = {};
    return overflow_;
  }
  ++error_count_;
  list_.push_back({Severity::kError, code, span, std::move(message), {}});
  return list_.back();
}

Diagnostic& Diagnostics::AddWarning(Span span, uint16_t code, std::string message) {
  if (error_count_ >= max_errors_) {
    overflow_ = {};
    return overflow_;
  }
  ++warning_count_;
  list_.push_back({Severity::kWarning, code, span, std::move(message), {}});
  return list_.back();
}

void Diagnostics::Append(const Diagnostics& other) {
  for (const Diagnostic& d : other.list_) {
    if (d.severity == Severity::kError) {
      if (error_count_ >= max_errors_) continue;
      ++error_count_;
    } else {
      ++warning_count_;
    }
    list_.push_back(d);
  }
}

std::string Diagnostics::Format(const SourceFile& file) const {
  std::vector<const Diagnostic*> sorted;
  for (const Diagnostic& d : list_) sorted.push_back(&d);
  std::stable_sort(sorted.begin(), sorted.end(), [](const Diagnostic* a, const Diagnostic* b) {
    return a->span.begin < b->span.begin;
  });
  std::string out;
  for (const Diagnostic* d : sorted) {
    FormatOne(out, file, d->severity, d->span, d->message, CodeName(*d));
    for (const DiagnosticNote& n : d->notes)
      FormatOne(out, file, Severity::kNote, n.span, n.message, "");
  }
  if (error_count_ >= max_errors_)
    out += file.name() + ": note: too many errors, stopping after " + std::to_string(max_errors_) +
           "\n";
  return out;
}

}  // namespace ps1x
