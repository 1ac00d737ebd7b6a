#pragma once
// The "did you mean" of an unknown key: the nearest known key by edit distance.

#include <string>
#include <vector>

namespace xquad {

/// "unknown key (did you mean 'K'?)" when a known key is within max(2, |key|/3) edits of `key`, else
/// "unknown key (known here: A, B, ...)".
std::string UnknownKeyMessage(const std::string& key, const std::vector<std::string>& known);

}  // namespace xquad
