// ShaderKey and ShaderCache (<ps1x/ps1x_cache.h>).
//
// An entry is found by a digest of (kind, key text, file name, source bytes). It records the
// includes its compile read, each as the request (name, system, includer) and what answered
// it (path, content digest); reusing the entry repeats each request through the caller's
// handler and requires the same answer. The folder holds one file per digest
// ("PS1XENT1": the key text, file name, source digest and includes, then the saved result).
#include <bit>
#include <condition_variable>
#include <filesystem>
#include <list>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>

#include "frontend/preprocess.h"
#include "ps1x/ps1x_cache.h"
#include "runtime/api/cache_format.h"
#include "runtime/api/internal.h"
#include "runtime/api/saved.h"
#include "runtime/io/file_io.h"

namespace ps1x {
namespace {

constexpr std::string_view kEntryMagic = "PS1XENT1";

void Field(std::string& out, std::string_view name, std::string_view value) {
  out += name;
  out += '=';
  out += std::to_string(value.size());
  out += ':';
  out += value;
  out += '\n';
}

std::string Bits(float f) {
  return std::to_string(std::bit_cast<uint32_t>(f));
}

std::string ProfileText(const NumericProfile& p) {
  return p.name + " clamp=" + std::to_string(p.clamp_range) + " min=" + Bits(p.range_min) +
         " max=" + Bits(p.range_max) + " scale=" + Bits(p.scale) +
         " round=" + std::to_string(int(p.rounding)) +
         " quantize=" + std::to_string(p.quantize_register_writes) +
         std::to_string(p.quantize_constants) + std::to_string(p.quantize_color_inputs) +
         std::to_string(p.quantize_texture_fetches) + std::to_string(p.quantize_texcoords) +
         " quirks=" + std::to_string(p.quirk_coissued_cnd_selects_src1) +
         std::to_string(p.quirk_texbeml_clamp_luminance);
}

// One `#include` a compile read.
struct IncludeRead {
  std::string name;
  bool system = false;
  std::string includer;
  std::string path;     // empty when the request failed (then the compile failed too)
  api::Digest content;  // of the text
};

// The handler Compile() would use for `options`, as an IncludeCallback.
IncludeCallback HandlerOf(const CompileOptions& options) {
  if (options.include) return options.include;
  IncludeHandler fs = FileSystemIncludeHandler(options.include_dirs);
  return [fs](const std::string& name, bool system, const std::string& includer, std::string* path,
              std::string* text, std::string* error) {
    Result<IncludedFile> file = fs(name, system, includer);
    if (!file) {
      *error = file.error().message;
      return false;
    }
    *path = std::move(file->path);
    *text = std::move(file->text);
    return true;
  };
}

bool IncludesUnchanged(const std::vector<IncludeRead>& reads, const CompileOptions& options) {
  if (reads.empty()) return true;
  IncludeCallback handler = HandlerOf(options);
  for (const IncludeRead& read : reads) {
    std::string path, text, error;
    if (!handler(read.name, read.system, read.includer, &path, &text, &error)) return false;
    if (path != read.path || api::DigestOf(text) != read.content) return false;
  }
  return true;
}

// What the cache keeps per input.
struct Stored {
  std::string key_text;
  std::string file_name;
  api::Digest source{};
  std::vector<IncludeRead> includes;
  CompileResult result;
};

std::vector<std::byte> EncodeEntry(const Stored& s) {
  api::ByteWriter w(kEntryMagic);
  w.Str(s.key_text);
  w.Str(s.file_name);
  w.U64(s.source[0]);
  w.U64(s.source[1]);
  w.U64(s.includes.size());
  for (const IncludeRead& i : s.includes) {
    w.Str(i.name);
    w.U8(i.system);
    w.Str(i.includer);
    w.Str(i.path);
    w.U64(i.content[0]);
    w.U64(i.content[1]);
  }
  std::vector<std::byte> saved = api::SaveResult(s.result);
  w.Str(std::string_view(reinterpret_cast<const char*>(saved.data()), saved.size()));
  return w.Finish();
}

// The entry in `data` when it is one for exactly this input; else nullopt with `problem` set
// when the file is damaged (a different input under the same digest is no problem).
std::optional<Stored> DecodeEntry(std::span<const std::byte> data, const Stored& want,
                                  const CompileOptions& options, bool* stale,
                                  std::string* problem) {
  api::ByteReader r(data, kEntryMagic);
  Stored s;
  s.key_text = r.Str();
  s.file_name = r.Str();
  s.source[0] = r.U64();
  s.source[1] = r.U64();
  uint64_t n = r.Count(41);  // the smallest include record
  for (uint64_t k = 0; k < n && !r.failed(); ++k) {
    IncludeRead i;
    i.name = r.Str();
    i.system = r.U8() != 0;
    i.includer = r.Str();
    i.path = r.Str();
    i.content[0] = r.U64();
    i.content[1] = r.U64();
    s.includes.push_back(std::move(i));
  }
  std::string saved = r.Str();
  if (r.failed() || !r.at_end()) {
    *problem = "damaged (" + (r.failed() ? r.problem() : std::string("bytes after the end")) + ")";
    return std::nullopt;
  }
  if (s.key_text != want.key_text || s.file_name != want.file_name || s.source != want.source)
    return std::nullopt;
  if (!IncludesUnchanged(s.includes, options)) {
    *stale = true;
    return std::nullopt;
  }
  s.result = api::LoadResult(std::as_bytes(std::span(saved.data(), saved.size())), s.file_name,
                             /*validate_spirv=*/false);
  if (!s.result.ok()) {
    *problem = s.result.messages.empty() ? "unreadable" : s.result.messages.front().text;
    return std::nullopt;
  }
  return s;
}

}  // namespace

ShaderKey ShaderKey::Of(const CompileOptions& o) noexcept {
  ShaderKey key;
  try {
    std::string& t = key.text_;
    t = "ps1x-shader-key 1\n";
    if (o.numeric)
      Field(t, "numeric", ProfileText(*o.numeric));
    else
      Field(t, "precision", o.precision);
    std::string types, projected;
    for (int s = 0; s < kNumStages; ++s) {
      const TextureType type = o.texture_types[size_t(s)];
      // A value outside the enum (rejected when GLSL is written) is keyed by its number.
      types += (s ? "," : "") + (uint8_t(type) <= uint8_t(TextureType::kCube)
                                     ? std::string(TextureTypeName(type))
                                     : "#" + std::to_string(int(type)));
      projected += (s ? "," : "") + std::to_string(o.projected[size_t(s)]);
    }
    Field(t, "texture_types", types);
    Field(t, "projected", projected);
    Field(t, "flags",
          "strict=" + std::to_string(o.strict) + " glsl=" + std::to_string(o.emit_glsl) +
              " spirv=" + std::to_string(o.emit_spirv) +
              " validate=" + std::to_string(o.validate_spirv) +
              " skip_validation=" + std::to_string(o.skip_validation));
    for (const MacroDefine& d : o.defines) {
      Field(t, "define", d.name);
      Field(t, "value", d.value);
    }
    for (const std::string& dir : o.include_dirs) Field(t, "include_dir", dir);
    Field(t, "include", o.include ? "callback" : "file system");
    if (o.layout != ResourceLayout{}) {  // the default adds nothing, so its keys stay as they were
      const ResourceLayout& l = o.layout;
      std::string slots;
      for (const DescriptorSlot& d : l.textures)
        slots += std::to_string(d.set) + ":" + std::to_string(d.binding) + ",";
      Field(t, "layout",
            slots + "u=" + std::to_string(l.uniforms.set) + ":" +
                std::to_string(l.uniforms.binding) + " push=" + std::to_string(l.push_constants) +
                " bump_push=" + std::to_string(l.bump_in_push_constants) +
                " push_offset=" + std::to_string(l.push_constant_offset) +
                " push_max=" + std::to_string(l.max_push_constant_size) + " input_base=" +
                std::to_string(l.input_location_base) + " flat=" + std::to_string(l.flat_colors) +
                " output=" + std::to_string(int(l.output)));
    }
    if (!o.optimize) Field(t, "optimize", "0");  // the default adds nothing
    // Off adds nothing, so the keys of shaders without them stay as they were. The values
    // (DrawInputs::alpha_ref, fog_*) are uniforms and key nothing.
    if (o.alpha_func != AlphaFunc::kOff) Field(t, "alpha_func", std::to_string(int(o.alpha_func)));
    if (o.fog != FogMode::kOff) Field(t, "fog", std::to_string(int(o.fog)));
    // Known constants, by their bits (none adds nothing).
    for (size_t i = 0; i < o.constants.size(); ++i) {
      if (!o.constants[i]) continue;
      std::string bits;
      for (float f : *o.constants[i]) bits += std::to_string(std::bit_cast<uint32_t>(f)) + ",";
      Field(t, "constant" + std::to_string(i), bits);
    }
    // Known inputs and stages, likewise (none adds nothing).
    auto bits_of = [](const Float4& v) {
      std::string bits;
      for (float f : v) bits += std::to_string(std::bit_cast<uint32_t>(f)) + ",";
      return bits;
    };
    for (size_t i = 0; i < o.known_colors.size(); ++i)
      if (o.known_colors[i])
        Field(t, "known_color" + std::to_string(i), bits_of(*o.known_colors[i]));
    for (size_t i = 0; i < o.known_texcoords.size(); ++i)
      if (o.known_texcoords[i])
        Field(t, "known_texcoord" + std::to_string(i), bits_of(*o.known_texcoords[i]));
    for (size_t s = 0; s < o.known_stages.size(); ++s) {
      if (!o.known_stages[s]) continue;
      const KnownStage& k = *o.known_stages[s];
      Field(t, "known_stage" + std::to_string(s),
            "format=" + std::to_string(int(k.format)) + " filter=" + std::to_string(int(k.filter)) +
                " address=" + std::to_string(int(k.address[0])) +
                std::to_string(int(k.address[1])) + std::to_string(int(k.address[2])) +
                " border=" + bits_of(k.border));
    }
    key.hash_ = api::Hash64(t);
  } catch (...) {
    // Out of memory: an empty key, which no compile result is ever stored under.
    key.text_.clear();
    key.hash_ = 0;
  }
  return key;
}

struct ShaderCache::Impl {
  ShaderCacheOptions options;

  // One input: a compile in flight (ready == false) or its outcome.
  struct Slot {
    bool ready = false;
    std::shared_ptr<const Stored> stored;  // null: the compile failed
    std::list<std::string>::iterator lru;
  };
  mutable std::mutex mutex;
  std::condition_variable done;
  std::unordered_map<std::string, Slot> slots;  // by digest text
  std::list<std::string> lru;                   // most recent first (ready slots only)
  Stats stats;

  void Problem(std::string what) {
    std::lock_guard lock(mutex);
    ++stats.disk_problems;
    stats.last_disk_problem = std::move(what);
  }

  std::string EntryPath(const std::string& id) const {
    return (std::filesystem::path(options.directory) / (id + ".ps1xc")).string();
  }

  std::optional<Stored> ReadDisk(const std::string& id, const Stored& want,
                                 const CompileOptions& options_) {
    if (options.directory.empty()) return std::nullopt;
    const std::string path = EntryPath(id);
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return std::nullopt;
    Result<std::string> bytes = ReadInputFile(path);
    if (!bytes) {
      Problem("cannot read '" + io::ShowPath(path) + "': " + bytes.error().message);
      return std::nullopt;
    }
    std::string problem;
    bool stale = false;
    std::optional<Stored> s = DecodeEntry(std::as_bytes(std::span(bytes->data(), bytes->size())),
                                          want, options_, &stale, &problem);
    if (stale) {
      std::lock_guard lock(mutex);
      ++stats.stale;
    }
    if (!s && !problem.empty()) Problem("'" + io::ShowPath(path) + "' is " + problem);
    return s;
  }

  void WriteDisk(const std::string& id, const Stored& s) {
    if (options.directory.empty()) return;
    if (Status made = io::CreateFolder(options.directory); !made) {
      Problem(made.error().message);
      return;
    }
    std::vector<std::byte> bytes = EncodeEntry(s);
    Status written = io::WriteFileAtomic(
        EntryPath(id), std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
    if (!written) {
      Problem(written.error().message);
      return;
    }
    std::lock_guard lock(mutex);
    ++stats.disk_writes;
  }

  // Records a finished slot (or drops it for a failed compile) and wakes the waiters.
  void Finish(const std::string& id, std::shared_ptr<const Stored> stored) noexcept {
    try {
      Record(id, std::move(stored));
    } catch (...) {
      // Out of memory (the LRU node): drop the slot, which allocates nothing, so that the
      // waiters compile for themselves.
      try {
        std::lock_guard lock(mutex);
        slots.erase(id);
        stats.entries = lru.size();
      } catch (...) {
      }
      done.notify_all();
    }
  }

  void Record(const std::string& id, std::shared_ptr<const Stored> stored) {
    std::lock_guard lock(mutex);
    auto it = slots.find(id);
    if (it != slots.end()) {
      if (stored) {
        it->second.ready = true;
        it->second.stored = std::move(stored);
        lru.push_front(id);
        it->second.lru = lru.begin();
        while (options.max_entries > 0 && lru.size() > options.max_entries) {
          slots.erase(lru.back());
          lru.pop_back();
        }
      } else {
        slots.erase(it);
      }
    }
    stats.entries = lru.size();
    done.notify_all();
  }

  template <typename CompileFn>
  CompileResult Get(char kind, std::span<const std::byte> source, std::string_view file_name,
                    const CompileOptions& options_, CompileFn&& compile);
};

template <typename CompileFn>
CompileResult ShaderCache::Impl::Get(char kind, std::span<const std::byte> source,
                                     std::string_view file_name, const CompileOptions& options_,
                                     CompileFn&& compile) {
  Stored want;
  want.key_text = ShaderKey::Of(options_).text();
  want.file_name = std::string(file_name);
  want.source = api::DigestOf(source);
  if (want.key_text.empty()) return compile(options_);
  std::string identity(1, kind);
  identity += want.key_text;
  identity += '\0';
  identity += want.file_name;
  identity += '\0';
  identity += api::DigestHex(want.source);
  const std::string id = api::DigestHex(api::DigestOf(identity));

  bool stale_in_memory = false;
  {
    std::unique_lock lock(mutex);
    for (;;) {
      auto it = slots.find(id);
      if (it == slots.end()) break;
      if (!it->second.ready) {
        done.wait(lock);  // another thread compiles this input
        continue;
      }
      std::shared_ptr<const Stored> stored = it->second.stored;
      lru.splice(lru.begin(), lru, it->second.lru);
      lock.unlock();
      if (stored->key_text == want.key_text && stored->file_name == want.file_name &&
          stored->source == want.source && IncludesUnchanged(stored->includes, options_)) {
        std::lock_guard relock(mutex);
        ++stats.memory_hits;
        return stored->result;
      }
      lock.lock();
      it = slots.find(id);
      stale_in_memory = true;  // the folder holds the same entry: do not read it
      if (it != slots.end() && it->second.ready && it->second.stored == stored) {
        ++stats.stale;
        lru.erase(it->second.lru);
        slots.erase(it);
      }
    }
    slots[id];  // in flight: ready == false
  }
  // Whatever happens below, the slot is finished, so that no waiter waits forever.
  std::shared_ptr<const Stored> finished;
  struct FinishOnExit {
    Impl* impl;
    const std::string& id;
    std::shared_ptr<const Stored>* stored;
    ~FinishOnExit() { impl->Finish(id, *stored); }
  } on_exit{this, id, &finished};

  if (std::optional<Stored> disk = stale_in_memory ? std::nullopt : ReadDisk(id, want, options_)) {
    {
      std::lock_guard lock(mutex);
      ++stats.disk_hits;
    }
    finished = std::make_shared<const Stored>(std::move(*disk));
    return finished->result;
  }

  // Compile, recording what the includes read.
  auto stored = std::make_shared<Stored>(std::move(want));
  CompileOptions recording = options_;
  IncludeCallback handler = HandlerOf(options_);
  std::vector<IncludeRead>* reads = &stored->includes;
  recording.include = [handler, reads](const std::string& name, bool system,
                                       const std::string& includer, std::string* path,
                                       std::string* text, std::string* error) {
    bool ok = handler(name, system, includer, path, text, error);
    reads->push_back({name, system, includer, ok ? *path : std::string(),
                      ok ? api::DigestOf(*text) : api::Digest{}});
    return ok;
  };
  CompileResult result = compile(recording);
  {
    std::lock_guard lock(mutex);
    ++stats.compiles;
  }
  // A failed compile is not kept; it is redone as the caller asked for it, so that its
  // diagnostics are exactly Compile()'s.
  if (!result.ok()) return compile(options_);
  stored->result = std::move(result);
  WriteDisk(id, *stored);
  finished = stored;
  return stored->result;
}

ShaderCache::ShaderCache(ShaderCacheOptions options) noexcept {
  try {
    impl_ = std::make_unique<Impl>();
    impl_->options = std::move(options);
  } catch (...) {
    impl_.reset();  // out of memory: every call compiles without caching
  }
}

ShaderCache::~ShaderCache() = default;

CompileResult ShaderCache::Compile(std::string_view source, std::string_view file_name,
                                   const CompileOptions& options) noexcept {
  auto direct = [&](const CompileOptions& o) { return ps1x::Compile(source, file_name, o); };
  if (!impl_ || source.size() > (size_t(64) << 20)) return direct(options);
  return api::Guard([&] { return "compiling '" + std::string(file_name) + "' through the cache"; },
                    [&] {
                      return impl_->Get('t', std::as_bytes(std::span(source.data(), source.size())),
                                        file_name, options, direct);
                    },
                    [&](api::Failure) { return direct(options); },
                    [] {
                      CompileResult r;
                      r.errors = 1;
                      return r;
                    });
}

CompileResult ShaderCache::CompileBytecode(std::span<const uint32_t> tokens,
                                           std::string_view file_name,
                                           const CompileOptions& options) noexcept {
  auto direct = [&](const CompileOptions& o) {
    return ps1x::CompileBytecode(tokens, file_name, o);
  };
  if (!impl_) return direct(options);
  return api::Guard(
      [&] { return "compiling '" + std::string(file_name) + "' through the cache"; },
      [&] { return impl_->Get('b', std::as_bytes(tokens), file_name, options, direct); },
      [&](api::Failure) { return direct(options); },
      [] {
        CompileResult r;
        r.errors = 1;
        return r;
      });
}

ShaderCache::Stats ShaderCache::stats() const noexcept {
  if (!impl_) return {};
  try {
    std::lock_guard lock(impl_->mutex);
    return impl_->stats;
  } catch (...) {
    return {};
  }
}

void ShaderCache::Clear() noexcept {
  if (!impl_) return;
  std::lock_guard lock(impl_->mutex);
  for (auto it = impl_->slots.begin(); it != impl_->slots.end();)
    it = it->second.ready ? impl_->slots.erase(it) : std::next(it);
  impl_->lru.clear();
  impl_->stats.entries = 0;
}

}  // namespace ps1x
