#include "frontend/ir/analysis.h"

#include "frontend/support/check.h"

namespace ps1x::ir {
namespace {

constexpr WriteMask kXy = 0x3;
constexpr WriteMask kXyw = 0xB;

WriteMask CoordMask(CoordUse use) {
  switch (use) {
    case CoordUse::kNone:
    case CoordUse::kByTextureType:
      return 0;
    case CoordUse::kXy:
      return kXy;
    case CoordUse::kXyz:
      return kMaskRgb;
    case CoordUse::kXyzAndEyeW:
      return kMaskAll;
  }
  PS1X_UNREACHABLE("unknown coordinate use");
}

class Analyzer {
 public:
  explicit Analyzer(const Program& p) : program_(p), version_(p.version.code()) {}

  Access Run() {
    for (const Instruction& inst : program_.instructions) {
      const OpcodeInfo& info = Info(inst.op);
      Operands(inst);
      a_.writes_depth |= info.writes_depth();
      a_.discards |= info.discards();
      if (IsTexture(inst.op)) {
        a_.reads_texcoords = true;
        version_ >= 14 ? Ps14(inst) : Legacy(inst, info);
      } else if (info.bump_matrix() && inst.has_dst) {
        if (StageAccess* s = Stage(inst.dst.reg.index)) s->bump_matrix = true;
      }
    }
    return a_;
  }

 private:
  StageAccess* Stage(int index) {
    return index >= 0 && index < kNumStages ? &a_.stages[size_t(index)] : nullptr;
  }

  void Use(Register reg) {
    a_.registers[static_cast<size_t>(reg.file)] |= uint8_t(1u << reg.index);
  }

  void Operands(const Instruction& inst) {
    if (UsesDstRegister(inst, version_)) Use(inst.dst.reg);
    const WriteMask channels = SourceChannels(inst);
    for (int s = 0; s < inst.num_src; ++s) {
      const SrcOperand& src = inst.src[s];
      Use(src.reg);
      const int i = src.reg.index;
      if (src.reg.file == RegFile::kInput) {
        a_.reads_colors = true;
        if (i < kNumColorRegisters)
          a_.color_read[size_t(i)] |=
              IsTexture(inst.op) ? kMaskAll : ThroughSwizzle(src.swizzle, channels);
      } else if (src.reg.file == RegFile::kConst) {
        if (i < kNumConstantRegisters) a_.const_read[size_t(i)] = true;
      } else if (src.reg.file == RegFile::kTexture) {
        a_.reads_texcoords = true;
      }
    }
  }

  // ps.1.0-1.3: the operand number is the stage and the coordinate set.
  void Legacy(const Instruction& inst, const OpcodeInfo& info) {
    const int m = inst.dst.reg.index;
    StageAccess* s = Stage(m);
    if (s == nullptr) return;
    if (info.samples_stage()) {
      s->sampled = true;
      s->projectable_fetch |= info.projectable();
    }
    s->coord_mask |= CoordMask(info.coords);
    s->coords_by_texture_type |= info.coords == CoordUse::kByTextureType;
    // texm3x3vspec: the eye vector is the w of the three coordinate sets of the sequence.
    if (info.coords == CoordUse::kXyzAndEyeW)
      for (int k = 1; k <= 2; ++k)
        if (StageAccess* pad = Stage(m - k)) pad->coord_mask |= kMaskA;
    s->bump_matrix |= info.bump_matrix();
    s->bump_luminance |= info.bump_luminance();
  }

  // ps.1.4: t# sources are the coordinate sets; the destination number is the stage.
  void Ps14(const Instruction& inst) {
    const OpcodeInfo& info = Info(inst.op);
    if (info.samples_stage())
      if (StageAccess* s = Stage(inst.dst.reg.index)) s->sampled = true;
    if (info.num_src > 0 && inst.src[0].reg.file == RegFile::kTexture) {
      const SrcOperand& src = inst.src[0];
      const bool xyw = src.swizzle == kSwizzleXyw || src.mod == SrcMod::kDw;
      if (StageAccess* s = Stage(src.reg.index)) s->coord_mask |= xyw ? kXyw : kMaskRgb;
    }
    if (info.dst == DstUse::kTested && inst.dst.reg.file == RegFile::kTexture)
      if (StageAccess* s = Stage(inst.dst.reg.index)) s->coord_mask |= kMaskRgb;
  }

  const Program& program_;
  const int version_;
  Access a_;
};

}  // namespace

WriteMask ThroughSwizzle(Swizzle s, WriteMask channels) {
  WriteMask m = 0;
  for (int ch = 0; ch < 4; ++ch)
    if (channels & (1 << ch)) m |= WriteMask(1u << SwizzleComponent(s, ch));
  return m;
}

WriteMask WrittenMask(const Instruction& inst) {
  if (!inst.has_dst) return 0;
  switch (Info(inst.op).dst) {
    case DstUse::kMasked:
      return inst.dst.mask;
    case DstUse::kWhole:
    case DstUse::kReserved:
      return kMaskAll;
    case DstUse::kNone:
    case DstUse::kTested:
    case DstUse::kRead:
      return 0;
  }
  PS1X_UNREACHABLE("unknown destination use");
}

bool WritesRegister(const Instruction& inst) {
  if (!inst.has_dst) return false;
  switch (Info(inst.op).dst) {
    case DstUse::kMasked:
    case DstUse::kWhole:
      return true;
    case DstUse::kNone:
    case DstUse::kReserved:
    case DstUse::kTested:
    case DstUse::kRead:
      return false;
  }
  PS1X_UNREACHABLE("unknown destination use");
}

bool UsesDstRegister(const Instruction& inst, int version_code) {
  if (!inst.has_dst) return false;
  switch (Info(inst.op).dst) {
    case DstUse::kMasked:
    case DstUse::kWhole:
    case DstUse::kRead:
      return true;
    case DstUse::kTested:
      return version_code >= 14;
    case DstUse::kNone:
    case DstUse::kReserved:
      return false;
  }
  PS1X_UNREACHABLE("unknown destination use");
}

WriteMask SourceChannels(const Instruction& inst) {
  switch (Info(inst.op).src_read) {
    case SrcRead::kDstMask:
      return inst.has_dst ? inst.dst.mask : 0;
    case SrcRead::kRg:
      return kMaskRg;
    case SrcRead::kRgb:
      return kMaskRgb;
    case SrcRead::kAll:
      return kMaskAll;
  }
  PS1X_UNREACHABLE("unknown source read");
}

WriteMask SourceReadMask(const Instruction& inst, int j) {
  return ThroughSwizzle(inst.src[size_t(j)].swizzle, SourceChannels(inst));
}

Access Analyze(const Program& program) {
  return Analyzer(program).Run();
}

bool WritesDepthBefore(const Program& program, size_t end) {
  for (size_t i = 0; i < end && i < program.instructions.size(); ++i)
    if (Info(program.instructions[i].op).writes_depth()) return true;
  return false;
}

bool WritesDepth(const Program& program) {
  return WritesDepthBefore(program, program.instructions.size());
}

}  // namespace ps1x::ir
