// "Did you mean ...?" for a misspelt mnemonic or register name.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace ps1x {

/// The instruction mnemonic (or `def`, `phase`) nearest to `lower` (lower case), when one is
/// clearly nearest: at most 2 edits away (1 for names of up to 3 letters), counting a swap of
/// two neighbouring letters as one edit, and no other candidate equally near.
std::optional<std::string> NearestMnemonic(std::string_view lower);

/// The register name (r0-r5, t0-t5, c0-c7, v0, v1) nearest to `lower` in the same sense, at
/// most 1 edit away; a letter typed for a look-alike digit (`o` for 0, `l` or `i` for 1) is
/// read as that digit first.
std::optional<std::string> NearestRegister(std::string_view lower);

/// `text` + " (did you mean 'S'?)" style: "; did you mean 'S'?" when there is a suggestion.
std::string DidYouMean(const std::optional<std::string>& suggestion);

}  // namespace ps1x
