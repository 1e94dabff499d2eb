#include "runtime/fuzz/reduce.h"

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include "frontend/ir/printer.h"
#include "frontend/ir/verify.h"
#include "runtime/fuzz/generator.h"
#include "runtime/scene/scene_loader.h"

namespace ps1x::fuzz {
namespace {

using Json = nlohmann::ordered_json;

int CountInstructions(const ir::Program& p) {
  int n = 0;
  for (const ir::Instruction& in : p.instructions) n += in.op == ir::Opcode::kNop ? 0 : 1;
  return n;
}

// Removes instructions [first, first + count); the partner of a removed half stands alone.
ir::Program Remove(const ir::Program& p, size_t first, size_t count) {
  ir::Program q = p;
  q.instructions.clear();
  for (size_t i = 0; i < p.instructions.size(); ++i) {
    if (i >= first && i < first + count) continue;
    ir::Instruction in = p.instructions[i];
    // A `+` whose partner was removed is no longer co-issued.
    if (in.coissue && count > 0 && i == first + count) in.coissue = false;
    q.instructions.push_back(in);
  }
  if (p.phase_index >= 0) {
    int removed_before = 0;
    for (size_t i = first; i < first + count && i < p.instructions.size(); ++i)
      if (int(i) < p.phase_index) ++removed_before;
    q.phase_index = p.phase_index - removed_before;
  }
  return q;
}

class Reducer {
 public:
  Reducer(const FailPredicate& fails, int max_tests) : fails_(fails), max_tests_(max_tests) {}

  Reduction Run(const std::string& shader, const Json& scene) {
    Reduction r;
    auto program = CompileShader(shader);
    scene_ = scene;
    if (!program) {
      r.shader = shader;
      r.scene = scene;
      return r;
    }
    program_ = *program;
    text_ = shader;
    for (int round = 0; round < 8 && !Exhausted(); ++round) {
      const int before = tests_;
      bool changed = false;
      changed |= RemoveInstructions();
      changed |= SimplifyInstructions();
      changed |= RemoveDefs();
      changed |= SimplifyScene();
      if (!changed || tests_ == before) break;
    }
    PruneScene();
    r.shader = text_;
    r.scene = scene_;
    r.scene["shader_source"] = text_;
    r.tests = tests_;
    r.instructions = CountInstructions(program_);
    r.budget_exhausted = Exhausted();
    return r;
  }

 private:
  bool Exhausted() const { return tests_ >= max_tests_; }

  // Tries a program (and optionally a scene); keeps both when valid and still failing.
  bool TryProgram(const ir::Program& candidate, const Json* scene = nullptr) {
    if (Exhausted()) return false;
    ir::CheckValid(candidate, ir::VerifyLevel::kStructure, "the reducer");
    const std::string text = ir::Print(candidate);
    auto compiled = CompileShader(text);
    if (!compiled) return false;
    Json s = scene ? *scene : scene_;
    s["shader_source"] = text;
    ++tests_;
    if (!fails_(text, s)) return false;
    program_ = *compiled;
    text_ = text;
    scene_ = std::move(s);
    return true;
  }

  bool TryScene(const Json& candidate) {
    if (Exhausted() || candidate == scene_) return false;
    Json s = candidate;
    s["shader_source"] = text_;
    ++tests_;
    if (!fails_(text_, s)) return false;
    scene_ = std::move(s);
    return true;
  }

  bool RemoveInstructions() {
    bool changed = false;
    size_t chunk = program_.instructions.size() / 2;
    if (chunk == 0) chunk = 1;
    while (chunk >= 1 && !Exhausted()) {
      bool removed = false;
      for (size_t first = 0; first + chunk <= program_.instructions.size() && !Exhausted();) {
        if (TryProgram(Remove(program_, first, chunk))) {
          removed = changed = true;
        } else {
          first += chunk;
        }
      }
      if (!removed) {
        if (chunk == 1) break;
        chunk /= 2;
      }
    }
    return changed;
  }

  // The constant registers the program or the scene already provides.
  std::vector<int> KnownConstants() const {
    std::vector<int> out;
    for (const ir::Constant& c : program_.defs) out.push_back(c.index);
    if (scene_.contains("constants"))
      for (auto it = scene_["constants"].begin(); it != scene_["constants"].end(); ++it)
        out.push_back(std::stoi(it.key().substr(1)));
    return out;
  }

  bool SimplifyInstructions() {
    bool changed = false;
    for (size_t i = 0; i < program_.instructions.size() && !Exhausted(); ++i) {
      auto attempt = [&](auto&& edit) {
        if (i >= program_.instructions.size()) return;
        ir::Program q = program_;
        if (!edit(q.instructions[i])) return;
        changed |= TryProgram(q);
      };
      const bool texture = ir::IsTexture(program_.instructions[i].op);
      attempt([](ir::Instruction& in) { return std::exchange(in.coissue, false); });
      attempt([](ir::Instruction& in) { return std::exchange(in.saturate, false); });
      attempt([](ir::Instruction& in) { return std::exchange(in.shift, int8_t(0)) != 0; });
      for (int s = 0; s < ir::kMaxSources; ++s) {
        attempt([s](ir::Instruction& in) {
          if (s >= in.num_src || in.src[s].mod == ir::SrcMod::kNone) return false;
          in.src[s].mod = ir::SrcMod::kNone;
          return true;
        });
        if (texture) continue;
        attempt([s](ir::Instruction& in) {
          if (s >= in.num_src || in.src[s].swizzle == ir::kSwizzleIdentity) return false;
          in.src[s].swizzle = ir::kSwizzleIdentity;
          return true;
        });
        for (int c : KnownConstants())
          attempt([s, c](ir::Instruction& in) {
            if (s >= in.num_src) return false;
            const ir::Register reg{ir::RegFile::kConst, uint8_t(c)};
            if (in.src[s].reg == reg && in.src[s].mod == ir::SrcMod::kNone) return false;
            in.src[s] = ir::SrcOperand{};
            in.src[s].reg = reg;
            return true;
          });
      }
      if (texture) continue;
      attempt([](ir::Instruction& in) {
        if (!in.has_dst || in.dst.mask == ir::kMaskAll || in.op == ir::Opcode::kBem) return false;
        in.dst.mask = ir::kMaskAll;
        return true;
      });
      attempt([](ir::Instruction& in) {  // the operation itself: a mov of its first source
        if (in.op == ir::Opcode::kMov || in.op == ir::Opcode::kNop || in.num_src == 0) return false;
        in.op = ir::Opcode::kMov;
        in.num_src = 1;
        return true;
      });
    }
    return changed;
  }

  bool RemoveDefs() {
    bool changed = false;
    for (size_t d = 0; d < program_.defs.size() && !Exhausted();) {
      ir::Program q = program_;
      const ir::Constant c = q.defs[d];
      q.defs.erase(q.defs.begin() + long(d));
      Json s = scene_;
      Json v = Json::array();
      for (float x : c.value) v.push_back(double(x));
      s["constants"]["c" + std::to_string(c.index)] = v;
      if (TryProgram(q, &s))
        changed = true;
      else
        ++d;
    }
    return changed;
  }

  bool SimplifyScene() {
    bool changed = false;
    // (Keys are copied first: a kept candidate replaces scene_.)
    auto keys = [&](const char* key) {
      std::vector<std::string> out;
      if (scene_.contains(key))
        for (auto it = scene_[key].begin(); it != scene_[key].end(); ++it) out.push_back(it.key());
      return out;
    };
    for (const std::string& name : keys("inputs")) {
      const Json value = scene_["inputs"][name];
      if (!value.is_object() || !value.contains("top_left")) continue;
      Json s = scene_;
      s["inputs"][name] = value["top_left"];
      changed |= TryScene(s);
    }
    if (scene_.contains("constants")) {
      std::vector<std::string> names;
      for (auto it = scene_["constants"].begin(); it != scene_["constants"].end(); ++it)
        names.push_back(it.key());
      for (const std::string& n : names)
        for (int k = 0; k < 4 && !Exhausted(); ++k)
          for (double simple : {0.0, 1.0, 0.5}) {
            if (scene_["constants"][n][k] == Json(simple)) break;
            Json s = scene_;
            s["constants"][n][k] = simple;
            if (TryScene(s)) {
              changed = true;
              break;
            }
          }
    }
    for (int step = 0; step < 4 && !Exhausted(); ++step) {  // a smaller framebuffer
      const int w = scene_["size"][0].get<int>(), h = scene_["size"][1].get<int>();
      if (w <= 1 && h <= 1) break;
      Json s = scene_;
      s["size"] = {std::max(1, w / 2), std::max(1, h / 2)};
      if (!TryScene(s)) break;
      changed = true;
    }
    for (const std::string& stage : keys("textures")) {
      {
        const Json t = scene_["textures"][stage];
        if (t.contains("texels") && t["texels"].size() > 1) {
          Json s = scene_;
          Json& texels = s["textures"][stage]["texels"];
          for (size_t i = 1; i < texels.size(); ++i) texels[i] = texels[0];
          changed |= TryScene(s);
        }
        if (t.contains("filter") && t["filter"] != "point") {
          Json s = scene_;
          s["textures"][stage]["filter"] = "point";
          changed |= TryScene(s);
        }
        if (t.contains("bumpenv"))
          for (int k = 0; k < 4; ++k) {
            if (scene_["textures"][stage]["bumpenv"][k] == Json(0.0)) continue;
            Json s = scene_;
            s["textures"][stage]["bumpenv"][k] = 0.0;
            changed |= TryScene(s);
          }
      }
    }
    return changed;
  }

  // Drops what the reduced program no longer reads (the loader warns about unused inputs).
  void PruneScene() {
    const scene::ShaderUse use = scene::FindShaderUse(program_);
    Json s = scene_;
    auto prune = [&](const char* key, auto&& used) {
      if (!s.contains(key)) return;
      Json kept = Json::object();
      for (auto it = s[key].begin(); it != s[key].end(); ++it)
        if (used(it.key())) kept[it.key()] = it.value();
      if (kept.empty())
        s.erase(key);
      else
        s[key] = std::move(kept);
    };
    prune("constants", [&](const std::string& k) { return use.constants[std::stoi(k.substr(1))]; });
    prune("inputs", [&](const std::string& k) {
      const int n = std::stoi(k.substr(1));
      return k[0] == 'v' ? use.colors[n] : use.texcoords[n];
    });
    prune("textures", [&](const std::string& k) {
      const int n = std::stoi(k);
      return use.sampled[n] || use.bumpenv[n];
    });
    if (s == scene_) return;
    s["shader_source"] = text_;
    if (fails_(text_, s)) scene_ = std::move(s);
    ++tests_;
  }

  const FailPredicate& fails_;
  int max_tests_;
  int tests_ = 0;
  ir::Program program_;
  std::string text_;
  Json scene_;
};

}  // namespace

Reduction Reduce(const std::string& shader, const nlohmann::ordered_json& scene,
                 const FailPredicate& fails, int max_tests) {
  Reducer r(fails, max_tests);
  return r.Run(shader, scene);
}

}  // namespace ps1x::fuzz
