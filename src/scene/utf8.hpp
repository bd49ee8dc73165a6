// The one UTF-8 rule the scene code needs: how long the sequence starting at a byte is.
#pragma once

#include <cstddef>
#include <string_view>

namespace buoysim {

// The length (1-4) of the well-formed UTF-8 sequence starting at text[at], or 0 if none
// starts there (a stray continuation byte, an invalid lead byte, a sequence cut short).
constexpr std::size_t utf8SequenceLength(std::string_view text, std::size_t at) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(at);
  const std::size_t length = lead < 0x80           ? 1
                             : (lead >> 5) == 0x6  ? 2
                             : (lead >> 4) == 0xE  ? 3
                             : (lead >> 3) == 0x1E ? 4
                                                   : 0;
  if (length == 0 || at + length > text.size()) return 0;
  for (std::size_t i = 1; i < length; ++i)
    if ((byte(at + i) >> 6) != 0x2) return 0;
  return length;
}

static_assert(utf8SequenceLength("a", 0) == 1 && utf8SequenceLength("\xc3\xa9", 0) == 2 &&
              utf8SequenceLength("\xc3", 0) == 0 && utf8SequenceLength("\x80", 0) == 0);

}  // namespace buoysim
