#include "core/body/light_character.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>

#include <fmt/format.h>

namespace buoysim {

namespace {

// The lengths within a period (light_character.hpp says why these).
constexpr double kFlash_s = 0.5;
constexpr double kLongFlash_s = 2.0;
constexpr double kQuickFlash_s = 0.3, kQuickCycle_s = 1.0;          // 60 a minute
constexpr double kVeryQuickFlash_s = 0.2, kVeryQuickCycle_s = 0.5;  // 120 a minute
constexpr double kOccultation_s = 1.0, kOccultingGroupLight_s = 2.0;
constexpr double kDot_s = 0.5, kDash_s = 1.5, kMorseGap_s = 0.5;
constexpr double kClosingFactor = 2.0;  // the closing interval against the longest before it
constexpr double kIsophaseLeast_s = 1.0;
constexpr int kLargestGroup = 9;

constexpr std::string_view kExpected =
    "a light character in IALA notation: F, Fl T, Fl(n) T, LFl T, Q, Q(n) T, VQ, VQ(n) T, Iso T, Oc T, Oc(n) T or "
    "Mo(X) T, with n from 1 to 9, X a letter and T the period in seconds ('Fl(2) 10s')";

enum class Kind { Fixed, Flash, LongFlash, Quick, VeryQuick, Isophase, Occulting, Morse };

struct ClassWord {
  std::string_view word;
  Kind kind;
};
constexpr std::array kClassWords{ClassWord{"F", Kind::Fixed},         ClassWord{"Fl", Kind::Flash},
                                 ClassWord{"LFl", Kind::LongFlash},   ClassWord{"Q", Kind::Quick},
                                 ClassWord{"VQ", Kind::VeryQuick},    ClassWord{"Iso", Kind::Isophase},
                                 ClassWord{"Oc", Kind::Occulting},    ClassWord{"Mo", Kind::Morse}};

// International Morse code of A to Z.
constexpr std::array<std::string_view, 26> kMorse{".-",   "-...", "-.-.", "-..",  ".",   "..-.", "--.",
                                                  "....", "..",   ".---", "-.-",  ".-..", "--",  "-.",
                                                  "---",  ".--.", "--.-", ".-.",  "...", "-",    "..-",
                                                  "...-", ".--",  "-..-", "-.--", "--.."};

bool equalIgnoringCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

std::string seconds(double value_s) { return fmt::format("{:g} s", value_s); }

// What the notation says, before its timing is checked.
struct Notation {
  Kind kind = Kind::Fixed;
  std::string_view word;  // as written
  int group = 0;          // 0: none written
  char letter = 0;        // Mo
  std::optional<double> period_s;
};

class NotationReader {
 public:
  explicit NotationReader(std::string_view text) : text_(text) {}

  Notation read() {
    Notation notation;
    skipSpaces();
    const std::size_t wordStart = at_;
    while (at_ < text_.size() && std::isalpha(static_cast<unsigned char>(text_[at_]))) ++at_;
    notation.word = text_.substr(wordStart, at_ - wordStart);
    const auto known = std::find_if(kClassWords.begin(), kClassWords.end(),
                                    [&](const ClassWord& c) { return c.word == notation.word; });
    if (known == kClassWords.end()) fail(unknownClass(notation.word));
    notation.kind = known->kind;
    if (at_ < text_.size() && text_[at_] == '(') readGroup(notation);
    else if (notation.kind == Kind::Morse) fail("'Mo' needs its letter, as in 'Mo(A) 6s'");
    skipSpaces();
    if (at_ < text_.size()) notation.period_s = readPeriod();
    skipSpaces();
    if (at_ < text_.size()) fail(fmt::format("unexpected '{}' after the period", text_.substr(at_)));
    return notation;
  }

  // The notation is none of the characters read.
  [[noreturn]] void fail(const std::string& why) const {
    throw LightCharacterError(fmt::format("expected {}, found '{}' ({})", kExpected, text_, why));
  }
  // A character read, whose period does not fit it.
  [[noreturn]] void failTiming(const std::string& why) const {
    throw LightCharacterError(fmt::format("'{}': {}", text_, why));
  }

 private:
  void skipSpaces() {
    while (at_ < text_.size() && text_[at_] == ' ') ++at_;
  }

  std::string unknownClass(std::string_view word) const {
    if (word.empty()) return "it does not start with a class (F, Fl, LFl, Q, VQ, Iso, Oc or Mo)";
    for (const ClassWord& c : kClassWords)
      if (equalIgnoringCase(c.word, word)) return fmt::format("'{}' is no class (did you mean '{}'?)", word, c.word);
    return fmt::format("'{}' is none of the classes F, Fl, LFl, Q, VQ, Iso, Oc and Mo", word);
  }

  void readGroup(Notation& notation) {
    const std::size_t close = text_.find(')', at_);
    if (close == std::string_view::npos) fail("the '(' is not closed");
    const std::string_view inside = text_.substr(at_ + 1, close - at_ - 1);
    at_ = close + 1;
    switch (notation.kind) {
      case Kind::Fixed:
      case Kind::Isophase:
        fail(fmt::format("'{}' takes no group", notation.word));
      case Kind::Morse:
        if (inside.size() != 1 || inside[0] < 'A' || inside[0] > 'Z')
          fail(fmt::format("expected one capital letter A to Z in 'Mo(X)', found '({})'", inside));
        notation.letter = inside[0];
        return;
      default:
        if (inside.size() != 1 || inside[0] < '1' || inside[0] > '0' + kLargestGroup)
          fail(fmt::format("expected a group of 1 to {} in '{}(n)', found '({})'", kLargestGroup, notation.word,
                           inside));
        notation.group = inside[0] - '0';
    }
  }

  double readPeriod() {
    const std::string_view rest = text_.substr(at_);
    double period_s = 0.0;
    const auto [end, error] =
        std::from_chars(rest.data(), rest.data() + rest.size(), period_s, std::chars_format::fixed);
    const std::size_t length = static_cast<std::size_t>(end - rest.data());
    if (error != std::errc() || length == 0 || !std::isdigit(static_cast<unsigned char>(rest[0])) ||
        length >= rest.size() || rest[length] != 's')
      fail(fmt::format("expected the period after '{}' as a number of seconds and 's', as in '10s', found '{}'",
                       text_.substr(0, text_.find_last_not_of(' ', at_ - 1) + 1), rest));
    if (!(period_s > 0.0) || !std::isfinite(period_s)) failTiming("expected a period > 0 s");
    at_ += length + 1;
    return period_s;
  }

  std::string_view text_;
  std::size_t at_ = 0;
};

// The stretches of one group (a flash's group, an occulting light's, a Morse letter's), lit and
// dark in turn, before the interval that closes the period; and the group in words, for a
// period too short to hold it.
struct Group {
  std::vector<LightCharacter::Interval> intervals;
  std::string words;  // "its 2 flashes of 0.5 s with 1 s between them"
};

Group groupOf(const Notation& notation) {
  Group group;
  double end_s = 0.0;
  const auto add = [&](bool on, double duration_s) {
    end_s += duration_s;
    group.intervals.push_back({on, end_s});
  };
  const int n = std::max(notation.group, 1);
  if (notation.kind == Kind::Morse) {
    const std::string_view code = kMorse[static_cast<std::size_t>(notation.letter - 'A')];
    for (std::size_t i = 0; i < code.size(); ++i) {
      if (i > 0) add(false, kMorseGap_s);
      add(true, code[i] == '.' ? kDot_s : kDash_s);
    }
    group.words = fmt::format("the dots and dashes of {} ({}: {} and {}, {} apart)", notation.letter, code,
                              seconds(kDot_s), seconds(kDash_s), seconds(kMorseGap_s));
  } else if (notation.kind == Kind::Occulting) {
    for (int i = 0; i < n; ++i) {
      if (i > 0) add(true, kOccultingGroupLight_s);
      add(false, kOccultation_s);
    }
    group.words = n == 1 ? fmt::format("its eclipse of {}", seconds(kOccultation_s))
                         : fmt::format("its {} eclipses of {} with {} of light between them", n,
                                       seconds(kOccultation_s), seconds(kOccultingGroupLight_s));
  } else {
    double flash_s = kFlash_s, eclipse_s = 2.0 * kFlash_s;
    if (notation.kind == Kind::LongFlash) flash_s = kLongFlash_s, eclipse_s = 2.0 * kLongFlash_s;
    if (notation.kind == Kind::Quick) flash_s = kQuickFlash_s, eclipse_s = kQuickCycle_s - kQuickFlash_s;
    if (notation.kind == Kind::VeryQuick) flash_s = kVeryQuickFlash_s, eclipse_s = kVeryQuickCycle_s - kVeryQuickFlash_s;
    for (int i = 0; i < n; ++i) {
      if (i > 0) add(false, eclipse_s);
      add(true, flash_s);
    }
    group.words = n == 1 ? fmt::format("its flash of {}", seconds(flash_s))
                         : fmt::format("its {} flashes of {} with {} between them", n, seconds(flash_s),
                                       seconds(eclipse_s));
  }
  return group;
}

}  // namespace

LightCharacter LightCharacter::parse(std::string_view text) {
  NotationReader reader(text);
  const Notation notation = reader.read();
  LightCharacter character;
  const bool quick = notation.kind == Kind::Quick;
  const bool continuous = (quick || notation.kind == Kind::VeryQuick) && notation.group == 0;
  if (notation.kind == Kind::Fixed || continuous) {
    if (notation.period_s)
      reader.fail(notation.kind == Kind::Fixed
                      ? std::string("a fixed light has no period")
                      : fmt::format("a continuous {} flashes {} times a minute and has no period; a group of them is "
                                    "{}(n) T",
                                    notation.word, quick ? 60 : 120, notation.word));
    if (continuous)
      character.intervals_ = {{true, quick ? kQuickFlash_s : kVeryQuickFlash_s},
                              {false, quick ? kQuickCycle_s : kVeryQuickCycle_s}};
    return character;
  }
  if (!notation.period_s) {
    const std::size_t first = text.find_first_not_of(' ');
    const std::string_view written = text.substr(first, text.find_last_not_of(' ') + 1 - first);
    reader.fail(fmt::format("{} needs its period, as in '{} 10s'", written, written));
  }
  const double period_s = *notation.period_s;
  if (notation.kind == Kind::Isophase) {
    if (period_s < kIsophaseLeast_s)
      reader.failTiming(fmt::format("expected an isophase period of at least {} (each half at least a flash), found {}",
                                    seconds(kIsophaseLeast_s), seconds(period_s)));
    character.intervals_ = {{true, 0.5 * period_s}, {false, period_s}};
    return character;
  }
  Group group = groupOf(notation);
  double longest_s = 0.0, start_s = 0.0;
  for (const Interval& interval : group.intervals) {
    longest_s = std::max(longest_s, interval.end_s - start_s);
    start_s = interval.end_s;
  }
  const double groupLength_s = group.intervals.back().end_s;
  const double closing_s = kClosingFactor * longest_s;
  const bool closesLit = !group.intervals.back().on;
  if (period_s < groupLength_s + closing_s) {
    const std::string closing = closesLit ? "light" : "eclipse";
    const std::string why =
        group.intervals.size() == 1 && notation.kind != Kind::Morse
            ? fmt::format("{} needs {} of at least {} after it (twice its length)", group.words,
                          closesLit ? "light" : "an eclipse", seconds(closing_s))
            : fmt::format("{} take {}, and the {} after them must be at least {} (twice the longest interval "
                          "among them)",
                          group.words, seconds(groupLength_s), closing, seconds(closing_s));
    reader.failTiming(fmt::format("{}: expected a period of at least {}, found {}", why,
                                  seconds(groupLength_s + closing_s), seconds(period_s)));
  }
  character.intervals_ = std::move(group.intervals);
  character.intervals_.push_back({closesLit, period_s});
  return character;
}

bool LightCharacter::isOn(double t_s) const {
  if (intervals_.empty()) return true;
  const double period = intervals_.back().end_s;
  double phase_s = std::fmod(t_s, period);
  if (phase_s < 0.0) phase_s += period;
  for (const Interval& interval : intervals_)
    if (phase_s < interval.end_s) return interval.on;
  return intervals_.front().on;  // phase_s rounded up to the period: the next period's start
}

}  // namespace buoysim
