#include "scene/suggest.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

namespace buoysim {

namespace {

char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

// 'diameter_m' -> 'diameter', 'mass_per_length_kg_m' -> 'mass_per_length': the key
// without the unit words after it. Unit words are the short tokens ending a key.
std::string_view withoutUnit(std::string_view key) {
  constexpr std::string_view kUnitWords[] = {"m", "kg", "s", "s2", "n", "ns", "m2", "m3", "deg"};
  for (;;) {
    const size_t cut = key.rfind('_');
    if (cut == std::string_view::npos) return key;
    std::string tail(key.substr(cut + 1));
    std::transform(tail.begin(), tail.end(), tail.begin(), lower);
    if (std::find(std::begin(kUnitWords), std::end(kUnitWords), tail) == std::end(kUnitWords))
      return key;
    key = key.substr(0, cut);
  }
}

}  // namespace

int editDistance(std::string_view a, std::string_view b) {
  const size_t rows = a.size() + 1;
  const size_t cols = b.size() + 1;
  std::vector<int> d(rows * cols);
  const auto at = [cols, &d](size_t i, size_t j) -> int& { return d[i * cols + j]; };
  for (size_t i = 0; i < rows; ++i) at(i, 0) = static_cast<int>(i);
  for (size_t j = 0; j < cols; ++j) at(0, j) = static_cast<int>(j);
  for (size_t i = 1; i < rows; ++i) {
    for (size_t j = 1; j < cols; ++j) {
      const int substitution = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + substitution});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
        at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
    }
  }
  return at(rows - 1, cols - 1);
}

std::optional<std::string> closestMatch(std::string_view word,
                                        std::span<const std::string_view> candidates) {
  // About one edit in three letters, and at least one: close enough to be a typo,
  // far enough apart that unrelated keys are not offered.
  const int allowed = std::max(1, static_cast<int>(word.size() + 1) / 3);
  std::optional<std::string> best;
  int bestDistance = allowed + 1;
  for (std::string_view candidate : candidates) {
    const int distance =
        std::min(editDistance(word, candidate), editDistance(word, withoutUnit(candidate)));
    if (distance < bestDistance) {
      bestDistance = distance;
      best = std::string(candidate);
    }
  }
  return best;
}

std::string decimalCommaHint(std::string_view key) {
  const bool digits = !key.empty() && std::all_of(key.begin(), key.end(),
                                                  [](unsigned char c) { return std::isdigit(c) != 0; });
  return digits ? " (inside {...} a ',' separates entries: write decimals with '.', e.g. 1.5)" : "";
}

std::string joinWords(std::span<const std::string_view> words) {
  std::string text;
  for (std::string_view word : words) {
    if (!text.empty()) text += ", ";
    text += word;
  }
  return text;
}

}  // namespace buoysim
