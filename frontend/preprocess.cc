#include "frontend/preprocess.h"

#include <algorithm>
#include <boost/wave.hpp>
#include <boost/wave/cpplexer/cpp_lex_iterator.hpp>
#include <boost/wave/cpplexer/cpp_lex_token.hpp>
#include <cctype>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "frontend/parser_codes.h"

namespace ps1x {
namespace {

namespace pc = parse_codes;
namespace wave = boost::wave;

// File names given to the library: "<index>|<path>", the index into State::files, so that
// token positions name the file without a lookup. The library may make the name absolute
// (prefixing the working folder), so the key is searched after the last '/' before a '|'.
std::string FileKey(size_t index, const std::string& path) {
  return std::to_string(index) + "|" + path;
}
int FileIndex(std::string_view name) {
  for (size_t start = 0; start < name.size(); ++start) {
    if (start > 0 && name[start - 1] != '/') continue;
    size_t i = start;
    int v = 0;
    while (i < name.size() && i - start < 7 && name[i] >= '0' && name[i] <= '9')
      v = v * 10 + (name[i++] - '0');
    if (i > start && i < name.size() && name[i] == '|') return v;
  }
  return -1;
}

// Thrown from a hook when a limit is reached; ends preprocessing with one diagnostic.
struct LimitReached {
  uint16_t code;
  std::string message;
};

// Blanks what the C preprocessor must not read, keeping every other byte (and so every line
// and column) where it is: assembler comments (';' to the end of the line, outside C
// comments and the quoted name of a directive) and `#line` directives.
std::string PrepareText(std::string_view in) {
  std::string out(in);
  size_t n = out.size();
  bool line_start = true;  // only blanks since the line began
  bool directive = false;  // the line is a directive
  bool in_quote = false;   // in "..." on a directive line
  for (size_t i = 0; i < n; ++i) {
    char c = out[i];
    if (c == '\n' || c == '\r') {
      line_start = true;
      directive = in_quote = false;
      continue;
    }
    if (c == '/' && i + 1 < n && out[i + 1] == '*') {
      size_t close = out.find("*/", i + 2);
      if (close == std::string::npos) break;  // the library reports it
      i = close + 1;
      continue;
    }
    if (c == '/' && i + 1 < n && out[i + 1] == '/') {
      while (i + 1 < n && out[i + 1] != '\n' && out[i + 1] != '\r') ++i;
      continue;
    }
    if (c == '\\' && i + 1 < n && (out[i + 1] == '\n' || out[i + 1] == '\r')) {
      ++i;  // a continued line goes on with the same state
      if (out[i] == '\r' && i + 1 < n && out[i + 1] == '\n') ++i;
      continue;
    }
    if (directive && c == '"') in_quote = !in_quote;
    if (c == ';' && !in_quote) {
      while (i < n && out[i] != '\n' && out[i] != '\r') out[i++] = ' ';
      --i;
      continue;
    }
    if (line_start && c == '#') {
      directive = true;
      size_t j = i + 1;
      while (j < n && (out[j] == ' ' || out[j] == '\t')) ++j;
      if (out.compare(j, 4, "line") == 0 &&
          (j + 4 >= n ||
           !(std::isalnum(static_cast<unsigned char>(out[j + 4])) || out[j + 4] == '_'))) {
        for (size_t k = i; k < n && out[k] != '\n' && out[k] != '\r'; ++k) out[k] = ' ';
      }
    }
    if (c != ' ' && c != '\t' && c != '\v' && c != '\f') line_start = false;
  }
  return out;
}

// The deepest nesting of parentheses outside comments.
int ParenDepth(std::string_view text) {
  int depth = 0, deepest = 0;
  for (char c : text) {
    if (c == '(') deepest = std::max(deepest, ++depth);
    if (c == ')' && depth > 0) --depth;
  }
  return deepest;
}

struct State;

// The library reads every included file through this policy: the text was fetched by
// locate_include_file (below) through the IncludeHandler.
struct IncludeInput {
  template <typename IterContextT>
  class inner {
   public:
    template <typename PositionT>
    static void init_iterators(IterContextT& iter_ctx, PositionT const& act_pos,
                               wave::language_support language);

   private:
    std::string instring;
  };
};

// One file the preprocessor read (once, however often it is included).
struct FileEntry {
  std::shared_ptr<const SourceFile> file;
  std::string prepared;             // PrepareText(file->text()) plus a final newline
  std::set<uint32_t> define_lines;  // 1-based lines taken by #define directives
  std::vector<uint32_t> line_starts;

  void Init(std::shared_ptr<const SourceFile> f) {
    file = std::move(f);
    const std::string& t = file->text();
    prepared = PrepareText(t);
    if (prepared.empty() || prepared.back() != '\n') prepared += '\n';
    line_starts.push_back(0);
    for (uint32_t i = 0; i < t.size(); ++i)
      if (t[i] == '\n' || (t[i] == '\r' && (i + 1 >= t.size() || t[i + 1] != '\n')))
        line_starts.push_back(i + 1);
  }
};

// One inclusion of a file (the main file is inclusion 0).
struct Inclusion {
  int file = 0;
  int parent = -1;
  uint32_t parent_offset = 0;
};

struct State {
  const PreprocessOptions* options = nullptr;
  IncludeHandler include;
  std::vector<FileEntry> files;
  std::map<std::string, int> file_by_path;
  std::vector<Inclusion> inclusions;
  std::vector<int> open;     // the inclusions being read, innermost last
  std::string pending_text;  // the file locate_include_file read, for init_iterators
  std::string pending_path;
  std::string last_include_error;
  size_t includes_opened = 0;
  size_t expansion_tokens = 0;
  // Where the current macro expansion was written (the macro's name in normal text).
  int call_instance = -1;
  uint32_t call_offset = 0;
  uint32_t call_length = 0;

  // The inclusion a token of file `file` belongs to: the innermost open one of that file.
  int InclusionOf(int file) const {
    for (auto it = open.rbegin(); it != open.rend(); ++it)
      if (inclusions[size_t(*it)].file == file) return *it;
    for (size_t i = inclusions.size(); i-- > 0;)
      if (inclusions[i].file == file) return int(i);
    return -1;
  }
  bool Known(int file) const { return file >= 0 && size_t(file) < files.size(); }

  // Byte offset of 1-based (line, column) in file `index`, clamped to its text.
  uint32_t Offset(int index, unsigned line, unsigned column) const {
    if (!Known(index)) return 0;
    const FileEntry& inst = files[size_t(index)];
    const std::string& t = inst.file->text();
    if (line == 0) line = 1;
    if (line > inst.line_starts.size()) return uint32_t(t.size());
    uint32_t pos = inst.line_starts[line - 1];
    uint64_t off = uint64_t(pos) + (column > 0 ? column - 1 : 0);
    return uint32_t(std::min<uint64_t>(off, t.size()));
  }
  // The first non-blank byte of a 1-based line.
  uint32_t LineStart(int index, unsigned line) const {
    uint32_t pos = Offset(index, line, 1);
    if (!Known(index)) return pos;
    const std::string& t = files[size_t(index)].file->text();
    while (pos < t.size() && (t[pos] == ' ' || t[pos] == '\t')) ++pos;
    return pos;
  }
};

struct Hooks : wave::context_policies::default_preprocessing_hooks {
  State* state = nullptr;

  template <typename ContextT>
  bool locate_include_file(ContextT& ctx, std::string& file_path, bool is_system,
                           char const* /*current_name*/, std::string& dir_path,
                           std::string& native_name) {
    if (++state->includes_opened > size_t(kMaxIncludes))
      throw LimitReached{pc::kIncludeLimit, "more than " + std::to_string(kMaxIncludes) +
                                                " files are included; is an #include missing "
                                                "its guard?"};
    (void)ctx;
    std::string includer =
        state->open.empty()
            ? std::string()
            : state->files[size_t(state->inclusions[size_t(state->open.back())].file)].file->name();
    Result<IncludedFile> included = state->include(file_path, is_system, includer);
    if (!included) {
      state->last_include_error = included.error().message;
      return false;
    }
    std::string& path = included->path;
    auto known = state->file_by_path.find(path);
    int index = known != state->file_by_path.end() ? known->second : int(state->files.size());
    state->pending_path = path;
    state->pending_text = std::move(included->text);
    native_name = FileKey(size_t(index), path);
    dir_path = path;
    return true;
  }

  template <typename ContextT>
  void returning_from_include_file(ContextT const&) {
    if (state->open.size() > 1) state->open.pop_back();
  }

  template <typename ContextT, typename TokenT, typename ParametersT, typename DefinitionT>
  void defined_macro(ContextT const&, TokenT const& name, bool, ParametersT const&,
                     DefinitionT const& definition, bool is_predefined) {
    if (is_predefined) return;
    auto pos = name.get_position();
    int index = FileIndex(pos.get_file().c_str());
    if (!state->Known(index)) return;
    unsigned last = pos.get_line();
    for (auto const& t : definition) last = std::max<unsigned>(last, t.get_position().get_line());
    for (unsigned l = pos.get_line(); l <= last; ++l)
      state->files[size_t(index)].define_lines.insert(l);
  }

  template <typename TokenT>
  void NoteCall(TokenT const& call, size_t definition_size) {
    state->expansion_tokens += definition_size + 1;
    if (state->expansion_tokens > kMaxExpansionTokens)
      throw LimitReached{pc::kExpansionLimit, "macro expansion produces more than " +
                                                  std::to_string(kMaxExpansionTokens) + " tokens"};
    auto pos = call.get_position();
    int index = FileIndex(pos.get_file().c_str());
    if (!state->Known(index)) return;
    if (state->files[size_t(index)].define_lines.count(pos.get_line())) return;
    int inclusion = state->InclusionOf(index);
    if (inclusion < 0) return;
    state->call_instance = inclusion;
    state->call_offset = state->Offset(index, pos.get_line(), pos.get_column());
    state->call_length = uint32_t(call.get_value().size());
  }

  template <typename ContextT, typename TokenT, typename ContainerT, typename IteratorT>
  bool expanding_function_like_macro(ContextT const&, TokenT const&, std::vector<TokenT> const&,
                                     ContainerT const& definition, TokenT const& macrocall,
                                     std::vector<ContainerT> const&, IteratorT const&,
                                     IteratorT const&) {
    NoteCall(macrocall, definition.size());
    return false;
  }

  template <typename ContextT, typename TokenT, typename ContainerT>
  bool expanding_object_like_macro(ContextT const&, TokenT const&, ContainerT const& definition,
                                   TokenT const& macrocall) {
    NoteCall(macrocall, definition.size());
    return false;
  }
};

template <typename IterContextT>
template <typename PositionT>
void IncludeInput::inner<IterContextT>::init_iterators(IterContextT& iter_ctx,
                                                       PositionT const& act_pos,
                                                       wave::language_support language) {
  using iterator_type = typename IterContextT::iterator_type;
  State* state = iter_ctx.ctx.get_hooks().state;
  int index = FileIndex(iter_ctx.filename.c_str());
  if (index < 0 || size_t(index) > state->files.size()) index = int(state->files.size());
  if (size_t(index) == state->files.size()) {
    FileEntry entry;
    entry.Init(std::make_shared<SourceFile>(state->pending_path, std::move(state->pending_text)));
    if (ParenDepth(entry.prepared) > kMaxParenDepth)
      throw LimitReached{pc::kExpansionLimit, "parentheses in '" + entry.file->name() +
                                                  "' nest deeper than " +
                                                  std::to_string(kMaxParenDepth) + " levels"};
    state->file_by_path[state->pending_path] = index;
    state->files.push_back(std::move(entry));
  }
  Inclusion inc;
  inc.file = index;
  if (!state->open.empty()) {
    inc.parent = state->open.back();
    int parent_file = state->inclusions[size_t(inc.parent)].file;
    inc.parent_offset = state->LineStart(parent_file, act_pos.get_line());
  }
  state->open.push_back(int(state->inclusions.size()));
  state->inclusions.push_back(inc);
  iter_ctx.instring = state->files[size_t(index)].prepared;
  iter_ctx.first = iterator_type(iter_ctx.instring.begin(), iter_ctx.instring.end(),
                                 PositionT(iter_ctx.filename), language);
  iter_ctx.last = iterator_type();
}

using Token = wave::cpplexer::lex_token<>;
using LexIterator = wave::cpplexer::lex_iterator<Token>;
using Context = wave::context<std::string::iterator, LexIterator, IncludeInput, Hooks>;

// What the library says after its text for the error code (the directive, the expression,
// the file name), trimmed.
std::string Detail(const wave::preprocess_exception& e) {
  std::string what = e.description();
  std::string prefix = std::string(wave::preprocess_exception::error_text(e.get_errorcode()));
  size_t at = what.find(prefix);
  std::string text = at != std::string::npos ? what.substr(at + prefix.size()) : std::string();
  if (text.compare(0, 2, ": ") == 0) text = text.substr(2);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.pop_back();
  if (text.size() > 60) text = text.substr(0, 60) + "...";
  return text;
}

std::string Describe(const wave::preprocess_exception& e, const State& state) {
  using E = wave::preprocess_exception;
  std::string detail = Detail(e);
  auto quoted = [&](const char* what) {
    return std::string(what) + (detail.empty() ? "" : " '" + detail + "'");
  };
  switch (e.get_errorcode()) {
    case E::bad_include_file: {
      std::string m = "cannot include '" + detail + "'";
      if (!state.last_include_error.empty()) m += ": " + state.last_include_error;
      return m;
    }
    case E::bad_include_statement:
      return quoted("malformed #include") + "; write #include \"file\" or #include <file>";
    case E::include_nesting_too_deep:
      return "#include nests deeper than " + std::to_string(kMaxIncludeDepth) +
             " files; does a file include itself?";
    case E::error_directive:
      return "#error: " + (detail.empty() ? std::string("(no message)") : detail);
    case E::warning_directive:
      return "#warning: " + (detail.empty() ? std::string("(no message)") : detail);
    case E::ill_formed_expression:
      return quoted("malformed #if expression");
    case E::missing_matching_if:
      return quoted("directive without a matching #if");
    case E::missing_matching_endif:
      return "an #if, #ifdef or #ifndef is not closed by #endif before the end of the file";
    case E::unbalanced_if_endif:
      return "an included file ends inside an #if it opened; close it with #endif";
    case E::improperly_terminated_macro:
      return "a macro call is not closed; add the missing ')'";
    case E::too_few_macroarguments:
      return quoted("too few arguments in the call of macro");
    case E::too_many_macroarguments:
      return quoted("too many arguments in the call of macro");
    case E::macro_redefinition:
      return quoted("macro redefined differently:");
    case E::division_by_zero:
      return "division by zero in an #if expression";
    default: {
      std::string m = E::error_text(e.get_errorcode());
      return detail.empty() ? m : m + ": " + detail;
    }
  }
}

uint16_t CodeOf(const wave::preprocess_exception& e) {
  using E = wave::preprocess_exception;
  switch (e.get_errorcode()) {
    case E::bad_include_file:
    case E::bad_include_statement:
      return pc::kIncludeNotFound;
    case E::include_nesting_too_deep:
      return pc::kIncludeLimit;
    case E::error_directive:
      return pc::kErrorDirective;
    case E::warning_directive:
      return pc::kWarningDirective;
    default:
      return pc::kPreprocessorError;
  }
}

}  // namespace

bool NeedsPreprocessing(std::string_view text, const PreprocessOptions& options) {
  if (!options.defines.empty()) return true;
  bool line_start = true;
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (c == '\n' || c == '\r') {
      line_start = true;
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      size_t close = text.find("*/", i + 2);
      if (close == std::string_view::npos) return false;
      i = close + 1;
    } else if (c == ';' || (c == '/' && i + 1 < text.size() && text[i + 1] == '/')) {
      while (i + 1 < text.size() && text[i + 1] != '\n' && text[i + 1] != '\r') ++i;
    } else if (c == '#' && line_start) {
      return true;
    } else if (c != ' ' && c != '\t' && c != '\v' && c != '\f') {
      line_start = false;
    }
  }
  return false;
}

IncludeHandler FileSystemIncludeHandler(std::vector<std::string> dirs) {
  return [dirs = std::move(dirs)](const std::string& name, bool system,
                                  const std::string& includer) -> Result<IncludedFile> {
    namespace fs = std::filesystem;
    std::vector<fs::path> candidates;
    fs::path requested(name);
    if (requested.is_absolute()) {
      candidates.push_back(requested);
    } else {
      if (!system) {
        fs::path base = fs::path(includer).parent_path();
        candidates.push_back(base / requested);
      }
      for (const std::string& d : dirs) candidates.push_back(fs::path(d) / requested);
    }
    for (const fs::path& c : candidates) {
      std::error_code ec;
      if (!fs::exists(c, ec) || fs::is_directory(c, ec)) continue;
      Result<std::string> text = ReadInputFile(c.string());
      if (!text) {
        return Error{text.error().kind, "cannot read '" + c.lexically_normal().string() +
                                            "': " + text.error().message};
      }
      return IncludedFile{c.lexically_normal().string(), std::move(*text)};
    }
    std::string where;
    for (const fs::path& c : candidates)
      where += (where.empty() ? "" : ", ") + c.parent_path().lexically_normal().string();
    if (where.empty()) where = "no folder (give one with -I)";
    return Error{ErrorKind::kIo, "not found in " + where};
  };
}

SourceFile Preprocess(const SourceFile& file, const PreprocessOptions& options,
                      Diagnostics& diags) {
  State state;
  state.options = &options;
  state.include =
      options.include ? options.include : FileSystemIncludeHandler(options.include_dirs);
  {
    FileEntry main;
    main.Init(std::make_shared<SourceFile>(file.name(), file.text()));
    state.files.push_back(std::move(main));
    state.file_by_path[file.name()] = 0;
    state.inclusions.push_back({});
    state.open.push_back(0);
  }

  std::string out;
  std::vector<SourceMap::Segment> segments;
  // Diagnostics point at anchors appended after the output: one byte each, mapped to the
  // place the preprocessor reported.
  struct Pending {
    Severity severity;
    uint16_t code;
    int file;  // index into State::files
    uint32_t offset;
    std::string message;
  };
  std::vector<Pending> pending;
  auto report = [&](Severity sev, uint16_t code, int file_index, uint32_t offset,
                    std::string message) {
    pending.push_back({sev, code, file_index, offset, std::move(message)});
  };

  if (ParenDepth(state.files[0].prepared) > kMaxParenDepth) {
    report(Severity::kError, pc::kExpansionLimit, 0, 0,
           "parentheses nest deeper than " + std::to_string(kMaxParenDepth) + " levels");
  } else {
    std::string& input = state.files[0].prepared;
    try {
      Context ctx(input.begin(), input.end(), FileKey(0, file.name()).c_str());
      ctx.get_hooks().state = &state;
      ctx.set_language(wave::language_support(wave::support_c99 |
                                              wave::support_option_include_guard_detection |
                                              wave::support_option_no_character_validation));
      ctx.set_max_include_nesting_depth(kMaxIncludeDepth);
      for (const MacroDefinition& d : options.defines) {
        std::string def = d.name + "=" + d.value;
        try {
          ctx.add_macro_definition(def);
        } catch (const wave::cpp_exception&) {
          report(Severity::kError, pc::kPreprocessorError, 0, 0,
                 "invalid macro definition '-D " + def + "'; write -D NAME or -D NAME=VALUE");
        }
      }
      auto it = ctx.begin();
      auto end = ctx.end();
      bool finished = false;
      bool advance = false;  // step past the token a recoverable error was reported at
      size_t errors = 0;
      while (!finished) {
        try {
          if (advance) {
            advance = false;
            ++it;
          }
          for (; it != end; ++it) {
            const Token& t = *it;
            wave::token_id id = wave::token_id(t);
            if (id == wave::T_EOF || id == wave::T_EOI) continue;
            const auto& value = t.get_value();
            auto pos = t.get_position();
            int index = FileIndex(pos.get_file().c_str());
            int inclusion = state.Known(index) ? state.InclusionOf(index) : -1;
            SourceMap::Segment seg;
            seg.begin = uint32_t(out.size());
            bool mapped = false;
            if (inclusion >= 0 && !state.files[size_t(index)].define_lines.count(pos.get_line())) {
              seg.instance = uint32_t(inclusion);
              seg.offset = state.Offset(index, pos.get_line(), pos.get_column());
              seg.length = uint32_t(value.size());
              mapped = true;
            } else if (state.call_instance >= 0) {
              seg.instance = uint32_t(state.call_instance);
              seg.offset = state.call_offset;
              seg.length = state.call_length;
              mapped = true;
            }
            if (mapped) {
              const SourceMap::Segment* prev = segments.empty() ? nullptr : &segments.back();
              bool continues = prev && prev->instance == seg.instance &&
                               prev->length == seg.begin - prev->begin &&
                               prev->offset + prev->length == seg.offset;
              if (continues && seg.length == value.size())
                segments.back().length += seg.length;
              else
                segments.push_back(seg);
            }
            out.append(value.c_str(), value.size());
            if (out.size() > kMaxPreprocessedBytes)
              throw LimitReached{pc::kExpansionLimit,
                                 "the preprocessed shader is larger than " +
                                     std::to_string(kMaxPreprocessedBytes >> 20) + " MiB"};
          }
          finished = true;
        } catch (const wave::preprocess_exception& e) {
          int index = std::max(FileIndex(e.file_name()), 0);
          bool warning = e.get_errorcode() == wave::preprocess_exception::warning_directive;
          report(warning ? Severity::kWarning : Severity::kError, CodeOf(e), index,
                 state.LineStart(index, unsigned(e.line_no())), Describe(e, state));
          state.last_include_error.clear();
          if (!warning) ++errors;
          if (!e.is_recoverable() || errors >= 20)
            finished = true;
          else
            advance = true;
        } catch (const wave::cpplexer::lexing_exception& e) {
          int index = std::max(FileIndex(e.file_name()), 0);
          report(Severity::kError, pc::kPreprocessorError, index,
                 state.Offset(index, unsigned(e.line_no()), unsigned(e.column_no())),
                 e.description());
          ++errors;
          if (!e.is_recoverable() || errors >= 20)
            finished = true;
          else
            advance = true;
        }
      }
    } catch (const LimitReached& l) {
      report(Severity::kError, l.code, 0, 0, l.message);
    } catch (const wave::preprocess_exception& e) {
      int index = std::max(FileIndex(e.file_name()), 0);
      report(Severity::kError, CodeOf(e), index, state.LineStart(index, unsigned(e.line_no())),
             Describe(e, state));
    } catch (const wave::cpp_exception& e) {
      int index = std::max(FileIndex(e.file_name()), 0);
      report(Severity::kError, pc::kPreprocessorError, index,
             state.LineStart(index, unsigned(e.line_no())), e.description());
    } catch (const std::exception& e) {
      report(Severity::kError, pc::kPreprocessorError, 0, 0,
             std::string("the preprocessor failed: ") + e.what());
    }
  }

  auto map = std::make_shared<SourceMap>();
  for (const Inclusion& inc : state.inclusions)
    map->instances.push_back({state.files[size_t(inc.file)].file, inc.parent, inc.parent_offset});
  if (!pending.empty()) out += '\n';
  std::vector<Span> anchors;
  for (const Pending& p : pending) {
    uint32_t at = uint32_t(out.size());
    out += ' ';
    int inclusion = state.Known(p.file) ? state.InclusionOf(p.file) : 0;
    segments.push_back({at, uint32_t(std::max(inclusion, 0)), p.offset, 0});
    anchors.push_back({at, at + 1});
  }
  map->segments = std::move(segments);
  for (size_t i = 0; i < pending.size(); ++i) {
    if (pending[i].severity == Severity::kWarning)
      diags.AddWarning(anchors[i], pending[i].code, pending[i].message);
    else
      diags.AddError(anchors[i], pending[i].code, pending[i].message);
  }
  return SourceFile(file.name(), std::move(out), std::move(map));
}

}  // namespace ps1x
