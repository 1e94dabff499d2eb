// ps1x shader keys and caches: compile each (shader, options) pair once, in memory and
// optionally in a folder shared by runs, and save or load a compiled shader.
//
//   ps1x::ShaderCache cache({.directory = "/var/cache/game/ps1x"});
//   ps1x::CompileResult r = cache.Compile(text, "water.psh", options);  // compiles once
//
// A cached result is the result Compile() gives for the same input: the same GLSL, SPIR-V,
// reflection and diagnostics. What makes two inputs "the same" is
//   - the ShaderKey of the options (everything in CompileOptions that changes the output),
//   - the file name (diagnostics name it) and the source text or token stream, byte for byte,
//   - the files the shader `#include`s: each one is read again, through the options' include
//     callback or the file system, whenever a cached entry that read it is reused, and the
//     entry is compiled afresh if any of them changed,
//   - the ps1x version (a cache folder written by another version is not read).
// Only successful compiles (warnings allowed) are kept; a failed compile is cheap and is
// always redone. Every function here is noexcept, as in <ps1x/ps1x.h>.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ps1x_compile.h"

namespace ps1x {

/// Everything in CompileOptions that can change what Compile() produces, in a canonical,
/// hashable form: the precision text or the explicit profile with every field, the texture
/// type and projection of each stage, strict, emit_glsl, emit_spirv, validate_spirv,
/// skip_validation, the macros, the include folders and a layout other than the default. An
/// include callback cannot be keyed by identity: what it returns is checked through the files
/// it read (see above).
class PS1X_API ShaderKey {
 public:
  /// The key of `options`.
  static ShaderKey Of(const CompileOptions& options) noexcept;

  /// The canonical text, one `field=value` a line (the format of the cache folder's entries);
  /// equal texts are equal keys.
  const std::string& text() const noexcept { return text_; }
  /// A 64-bit hash of text() (XXH3), the same on every machine and in every run.
  uint64_t hash() const noexcept { return hash_; }

  friend bool operator==(const ShaderKey& a, const ShaderKey& b) noexcept {
    return a.hash_ == b.hash_ && a.text_ == b.text_;
  }

 private:
  std::string text_;
  uint64_t hash_ = 0;
};

struct ShaderKeyHash {
  size_t operator()(const ShaderKey& key) const noexcept { return size_t(key.hash()); }
};

struct ShaderCacheOptions {
  /// A folder for entries shared by runs and processes ("" = memory only). It is created when
  /// missing. Entries are written atomically (a temporary file renamed into place), so
  /// processes may share it; an entry that cannot be read, is damaged, or was written by
  /// another ps1x version is ignored and replaced.
  std::string directory;
  /// Results kept in memory; the least recently used one is dropped beyond this. 0 = no limit.
  size_t max_entries = 4096;
};

/// A thread-safe cache of compile results. Threads asking for the same input at the same
/// time share one compile.
class PS1X_API ShaderCache {
 public:
  explicit ShaderCache(ShaderCacheOptions options = {}) noexcept;
  ~ShaderCache();
  ShaderCache(const ShaderCache&) = delete;
  ShaderCache& operator=(const ShaderCache&) = delete;

  /// Compile(source, file_name, options), compiled at most once per distinct input.
  CompileResult Compile(std::string_view source, std::string_view file_name,
                        const CompileOptions& options = {}) noexcept;
  /// CompileBytecode(tokens, file_name, options), likewise.
  CompileResult CompileBytecode(std::span<const uint32_t> tokens, std::string_view file_name,
                                const CompileOptions& options = {}) noexcept;

  struct Stats {
    uint64_t memory_hits = 0;  ///< answered from memory
    uint64_t disk_hits = 0;    ///< answered from the folder
    uint64_t compiles = 0;     ///< compiled (misses, stale entries and failed compiles)
    uint64_t stale = 0;        ///< entries dropped because an included file changed
    uint64_t disk_writes = 0;  ///< entries written to the folder
    /// Folder entries that could not be written or read (a full disk, a damaged file): the
    /// cache went on without them. The last such problem is in `last_disk_problem`.
    uint64_t disk_problems = 0;
    std::string last_disk_problem;
    size_t entries = 0;  ///< results in memory now
  };
  Stats stats() const noexcept;

  /// Drops every result kept in memory (the folder is left as it is).
  void Clear() noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A successful compile result as bytes, to be kept by the application and given back to
/// LoadCompiled (by this ps1x version): its code, SPIR-V, reflection, diagnostics and token
/// stream. Empty when `result` is not ok().
PS1X_API std::vector<std::byte> SaveCompiled(const CompileResult& result) noexcept;

/// A result saved by SaveCompiled, equal to the one saved: the program is read back from its
/// canonical text and its GLSL regenerated (which must give the saved text), and the saved
/// SPIR-V is used as it is, so loading costs no glslang compile. On failure the result has one
/// error, E5020, naming `name` and saying why: not a saved shader, saved by another ps1x
/// version, or damaged.
PS1X_API CompileResult LoadCompiled(std::span<const std::byte> data,
                                    std::string_view name) noexcept;

}  // namespace ps1x
