// Diagnostic codes of the ps.1.x validator: one code per rule of the reference
// (docs/semantics.md, cited as §N). Errors print as E2xxx; the rules that only the D9
// documentation states (§10, last list) are warnings W27xx unless ValidateOptions::strict_d9
// makes them errors (the number stays the same).
//
// The list is an X-macro so that tests can walk every code:
//   X(Name, number, is_warning)  // one-line summary [section]
#pragma once

#include <cstdint>
#include <string_view>

// clang-format off
#define PS1X_VALIDATE_CODES(X)                                                                   \
  /* program and opcode */                                                                       \
  X(UnsupportedVersion,        2002, false)  /* the IR holds a version other than 1.0-1.4 [§1] */ \
  X(OpcodeVersion,             2001, false)  /* instruction not available in this version [§4.1] */ \
  /* registers */                                                                                \
  X(RegisterIndex,             2010, false)  /* register index out of range for the version [§2.1] */ \
  X(ReadOnlyDestination,       2011, false)  /* c# or v# written [§2.1] */                       \
  X(TexCoordWrite14,           2012, false)  /* ps.1.4 t# written [§2.1, §2.3] */                \
  X(TexCoordRead14,            2013, false)  /* ps.1.4 t# read by other than texld/texcrd/texkill [§2.3] */ \
  X(InputInPhase1,             2014, false)  /* ps.1.4 v# read in phase 1 [§2.1, §2.5] */        \
  X(TexDstRegister,            2015, false)  /* texture instruction destination not t# (1.0-1.3) / r# (1.4) [§4.4, §4.5] */ \
  X(TexSrcRegister,            2016, false)  /* texture instruction source of the wrong register type [§4.4, §4.5] */ \
  X(BemSrcRegister,            2017, false)  /* bem src0 not r#/c# or src1 not r# [§4.3, §10] */ \
  X(TexdepthRegister,          2018, false)  /* texdepth on a register other than r5 [§4.5] */   \
  /* read ports */                                                                               \
  X(ReadPorts,                 2020, false)  /* too many different registers of one type in one instruction [§2.2] */ \
  X(CoissueReadPorts,          2021, false)  /* more than 3 different registers of one type in a pair [§2.2] */ \
  /* slots and counts */                                                                         \
  X(ArithSlots,                2030, false)  /* too many arithmetic slots (per phase in 1.4) [§3.2] */ \
  X(TextureSlots,              2031, false)  /* too many texture slots (per phase in 1.4) [§3.2] */ \
  X(TotalSlots,                2032, false)  /* more than 8 slots in ps.1.0 (tex not counted) [§3.2] */ \
  X(CmpCount,                  2033, false)  /* more than 3 cmp in ps.1.2/1.3 [§3.2] */          \
  X(Dp4Count,                  2034, false)  /* more than 4 dp4 in ps.1.2/1.3 [§3.2] */          \
  X(BemCount,                  2035, false)  /* more than one bem [§3.2] */                      \
  X(TexdepthCount,             2036, false)  /* more than one texdepth [§10] */                  \
  /* order and phases */                                                                         \
  X(TextureAfterArith,         2040, false)  /* texture instruction after arithmetic in its block [§3.1] */ \
  X(PhaseVersion,              2041, false)  /* phase marker outside ps.1.4 [§2.5] */            \
  X(Phase2Only,                2042, false)  /* texkill/texdepth before the phase marker [§2.5] */ \
  X(BemPhase,                  2043, false)  /* bem outside phase 1 of a two-phase shader [§2.5, §10] */ \
  /* instruction modifiers */                                                                    \
  X(ShiftVersion,              2050, false)  /* _x8/_d4/_d8 outside ps.1.4 [§5.1] */             \
  X(TexInstructionModifier,    2051, false)  /* shift or _sat on a texture instruction [§4.4] */ \
  /* source modifiers */                                                                         \
  X(SrcX2Version,              2060, false)  /* _x2 source modifier outside ps.1.4 [§5.2] */     \
  X(DivideModifierOpcode,      2061, false)  /* _dz/_dw outside texld/texcrd (_dz: texld only) [§5.2, §4.5] */ \
  X(DivideModifierRegister,    2062, false)  /* _dz on other than r#, _dw on other than t# [§4.5] */ \
  X(DzCount,                   2063, false)  /* _dz more than twice [§4.5] */                    \
  X(DivideModifierSelector,    2064, false)  /* _dz without .xyz, _dw without .xyw [§4.5, §10] */ \
  X(TexSrcModifier,            2065, false)  /* source modifier on a texture instruction source [§4.4, §5.2] */ \
  X(TexSrcBx2,                 2066, false)  /* _bx2 on a non-texm* source in ps.1.0/1.1 [§4.4] */ \
  X(LrpSrc0Modifier,           2067, false)  /* lrp src0 modifier other than 1-r in 1.0-1.3 [§10] */ \
  X(CndSrc0Modifier,           2068, false)  /* modifier on cnd src0 in 1.0-1.3 [§10] */         \
  /* selectors */                                                                                \
  X(SelectorBlueVersion,       2070, false)  /* .b replicate in ps.1.0 [§5.3] */                 \
  X(SelectorBlueMask,          2071, false)  /* .b replicate without a .a destination mask [§5.3] */ \
  X(SelectorBlueDot,           2072, false)  /* .b replicate on dp3/dp4 in 1.1-1.3 [§5.3] */     \
  X(SelectorRedGreenVersion,   2073, false)  /* .r/.g replicate outside ps.1.4 [§5.3] */         \
  X(SelectorTexOnly,           2074, false)  /* .xyz/.xyw on an arithmetic source [§5.3] */      \
  X(SelectorUnsupported,       2075, false)  /* a swizzle that ps.1.x cannot express [§5.3] */   \
  X(SelectorOnTexture,         2076, false)  /* selector on a ps.1.0-1.3 texture source [§4.4, §5.3] */ \
  X(TexldSelector,             2077, false)  /* texld/texcrd source selector not .xyz/.xyw (r#: .xyz) [§4.5, §10] */ \
  X(TexCoordSelectorMix,       2078, false)  /* one t# read with both .xyz and .xyw [§4.5] */    \
  /* write masks */                                                                              \
  X(WriteMaskVersion,          2080, false)  /* mask other than rgba/rgb/a in 1.0-1.3 [§5.4] */  \
  X(Dp3Mask,                   2081, false)  /* dp3 mask other than rgb/rgba in 1.0-1.3 [§4.3, §5.4] */ \
  X(BemMask,                   2082, false)  /* bem mask other than .rg [§4.3] */                \
  X(TexWriteMask,              2083, false)  /* write mask on a texture instruction [§5.4] */    \
  X(TexcrdMask,                2084, false)  /* texcrd mask not .rgb, or .rg with _dw [§4.5, §10] */ \
  /* arithmetic operands */                                                                      \
  X(CndSrc0,                   2090, false)  /* cnd src0 not exactly r0.a in 1.0-1.3 [§4.3] */   \
  X(CmpDstAlias,               2091, false)  /* cmp destination is also a source in 1.2/1.3 [§4.3] */ \
  /* co-issue */                                                                                 \
  X(CoissueNoPartner,          2300, false)  /* '+' on the first arithmetic instruction of a block [§10] */ \
  X(CoissueChain,              2301, false)  /* two consecutive '+' instructions [§10] */        \
  X(CoissueOpcode,             2302, false)  /* nop/dp4/bem/texture instruction in a pair [§5.5, §10] */ \
  X(CoissueDp3Alpha,           2303, false)  /* co-issued dp3 that writes alpha [§10] */         \
  X(CoissueTwoDp3,             2304, false)  /* both halves are dp3 [§10] */                     \
  X(CoissueBothPipes,          2305, false)  /* a half writes both colour and alpha [§10] */     \
  X(CoissueSamePipe,           2306, false)  /* both halves write colour, or both alpha [§5.5, §10] */ \
  X(CoissueDst10,              2307, false)  /* ps.1.0 halves write different registers [§5.5] */ \
  /* ps.1.0-1.3 texture block */                                                                 \
  X(TexDstOrder,               2400, false)  /* texture destinations not strictly increasing [§10] */ \
  X(TexSrcNotBelowDst,         2401, false)  /* texture source t(n) with n >= m [§4.4] */        \
  X(TexmIncomplete,            2402, false)  /* texm3x2/texm3x3 sequence incomplete [§4.4, §10] */ \
  X(TexmDstSequence,           2403, false)  /* texm sequence destinations not m, m+1, m+2 [§10] */ \
  X(TexmSourceMismatch,        2404, false)  /* texm sequence with different sources [§10] */    \
  X(UnreadableTexResult,       2405, false)  /* read of a pad/texkill/texm3x2depth t# [§10] */   \
  X(Texm3x2depthRewrite,       2406, false)  /* write of a t# that texm3x2depth wrote [§10] */   \
  X(DependentReadDepth,        2407, false)  /* second level of dependent read [§10] */          \
  X(TexbemFeedsTexture,        2408, false)  /* texbem/texbeml result read by a texture instruction [§10] */ \
  X(TexArithDst10,             2409, false)  /* ps.1.0 arithmetic writes a t# [§10] */           \
  X(TexReadByBoth10,           2410, false)  /* ps.1.0 t# read by a texture and an arithmetic instruction [§10] */ \
  X(NegateSaturated,           2411, false)  /* ps.1.0/1.1 negate of a _sat result [§10] */      \
  /* ps.1.4 */                                                                                   \
  X(TexDstTwicePerPhase,       2500, false)  /* r# written by two texture instructions of a phase [§10] */ \
  X(DependentReadSameBlock,    2501, false)  /* texld from an r# of the same texture block [§10] */ \
  X(TexldRegSourcePhase1,      2502, false)  /* texld from r# in phase 1 [§2.5] */               \
  X(TexldRegSourceUnwritten,   2503, false)  /* texld r# source whose xyz phase 1 did not write [§2.5, §2.6] */ \
  X(TexdepthR5Reused,          2504, false)  /* r5 used after texdepth [§4.5] */                 \
  X(AlphaLostAtPhase,          2505, false)  /* r#.a read in phase 2 before it is written there [§2.3, §2.5] */ \
  /* reads of unwritten registers */                                                             \
  X(ReadUnwritten,             2600, false)  /* r# component read before any write [§2.3, §2.6, §10] */ \
  X(ReadUndefinedTexture,      2601, false)  /* ps.1.0-1.3 t# read before it is defined [§2.6] */ \
  X(OutputNotWritten,          2602, false)  /* a component of r0 never written [§2.6, §10] */   \
  /* D9-documented rules: warnings unless strict_d9 */                                           \
  X(TexbemSourceReread,        2700, true)   /* t# read by texbem/texbeml read again [§4.4, §10] */ \
  X(TexSrcBx2Documented,       2701, true)   /* _bx2 on texreg2ar/gb/texbem/texbeml in 1.2/1.3 [§4.4, §10] */ \
  X(ConstSrcModifier14,        2702, true)   /* source modifier on a constant in ps.1.4 [§2.3, §5.2] */
// clang-format on

namespace ps1x::validate_codes {

enum : uint16_t {
#define PS1X_CODE_ENUM(name, number, warning) k##name = number,
  PS1X_VALIDATE_CODES(PS1X_CODE_ENUM)
#undef PS1X_CODE_ENUM
};

struct CodeInfo {
  uint16_t number;
  std::string_view name;
  bool warning;  ///< a D9-documented rule (warning unless strict_d9)
};

inline constexpr CodeInfo kAllCodes[] = {
#define PS1X_CODE_INFO(name, number, warning) {number, #name, warning},
    PS1X_VALIDATE_CODES(PS1X_CODE_INFO)
#undef PS1X_CODE_INFO
};

}  // namespace ps1x::validate_codes
