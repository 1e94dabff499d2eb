// Successive multiplication: x^n for an integer n as the shortest chain of ps.1.x `mul`s whose
// intermediate values fit the registers.
//
// A chain is an addition chain 1 = a_0 < a_1 < ... < a_L = n with a_k = a_i + a_j (i, j < k):
// step k is `mul r, x^a_i, x^a_j`. Chains are enumerated by increasing length L (depth-first,
// pruned where even doubling every remaining step cannot reach n); the first one whose values
// can be held in the available registers is used, so L is the length of a shortest addition
// chain unless register pressure forces a longer one.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ps1x::bench {

struct AdditionChain {
  std::vector<int> values;               ///< a_0 = 1, ..., a_L = n
  std::vector<std::pair<int, int>> ops;  ///< ops[k - 1] = (i, j): a_k = a_i + a_j
};

/// Register of each value (-1 for x when it is read from v0), with the final value in
/// register 0, or nullopt when more than `registers` would be live at once.
/// `x_in_register`: x occupies a register of its own (ps.1.4 texcrd) instead of v0.
std::optional<std::vector<int>> AllocateRegisters(const AdditionChain& chain, bool x_in_register,
                                                  int registers);

struct ChainProgram {
  AdditionChain chain;
  std::string text;            ///< the ps.1.x program, result in r0
  std::string description;     ///< "ps.1.1, 5 mul: 1,2,4,8,9,18"
  bool x_from_texcrd = false;  ///< x comes from t0 through texcrd (else from v0)
};

/// The program for x^n, n >= 2: ps.1.1 (r0, r1, x in v0) when a chain of at most 8 steps
/// fits, else ps.1.4 (r0-r5; one phase with x in v0 up to 8 steps, two phases with x from
/// t0 through texcrd up to 16). nullopt when no chain of at most 16 steps fits.
std::optional<ChainProgram> SuccessiveMultiplication(int n);

}  // namespace ps1x::bench
