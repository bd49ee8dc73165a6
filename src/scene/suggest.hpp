// "Did you mean ...?" for misspelt keys and enum values, and what a strange key may be.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace buoysim {

// Edit distance counting insertions, deletions, substitutions and swaps of adjacent
// letters (optimal string alignment), ignoring case: 'heigth' is one edit from 'height'.
int editDistance(std::string_view a, std::string_view b);

// The candidate closest to word, if it is close enough to be what was meant. A key is
// also compared without its unit suffix, so 'diamter' finds 'diameter_m'.
std::optional<std::string> closestMatch(std::string_view word, std::span<const std::string_view> candidates);

// " (inside {...} a ',' separates entries: ...)" for a key of digits only, which is what
// "{depth_m: 1,5}" gives (depth_m: 1 and a key '5'); "" for any other key.
std::string decimalCommaHint(std::string_view key);

// "a, b, c": the allowed words, for a message.
std::string joinWords(std::span<const std::string_view> words);

}  // namespace buoysim
