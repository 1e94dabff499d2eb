// Metamorphic variants: rewrites of a program that must not change its output in any
// profile, by the float32 semantics of semantics.h:
//   commute    swap the sources of add, mul, dp3, dp4 and the factors of mad (IEEE addition and
//              multiplication are commutative, and dp3/dp4 sum the same products in the same
//              order);
//   via_free   compute an instruction into a register the program never uses, then mov it to
//              the original destination (Store is idempotent: a stored value is in range and
//              on the grid, so clamping and quantizing it again gives it back);
//   split      issue the halves of a co-issued pair one after the other, when the second half
//              does not read what the first writes (co-issued cnd excluded: its quirk depends
//              on the `+`);
//   join       co-issue two adjacent independent instructions, one writing colour only and the
//              other alpha only, where the pairing rules allow;
//   identity   append `mov r0, r0` (Store of a stored value is the value).
// Every variant is validated; a rewrite the rules forbid (slots, pairing) is not offered.
#pragma once

#include <string>
#include <vector>

#include "frontend/ir/program.h"
#include "runtime/fuzz/generator.h"

namespace ps1x::fuzz {

struct Variant {
  std::string kind;  ///< "commute", "via_free", "split", "join", "identity"
  std::string shader;
  ir::Program program;
};

/// Up to `max` valid variants of `program`, chosen with `rng`.
std::vector<Variant> MetamorphicVariants(const ir::Program& program, Rng& rng, int max);

}  // namespace ps1x::fuzz
