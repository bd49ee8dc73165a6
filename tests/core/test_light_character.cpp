// A lantern's character (core/body/light_character.hpp): the rhythm it shows, sampled over its
// periods against the IALA/IHO definitions of its class (a flash shorter than the eclipse after
// it, the light longer than the dark for occulting, equal for isophase; the quick rates per
// minute), the lengths chosen for it, and the notations refused with what was expected.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/body/light_character.hpp"

namespace buoysim {
namespace {

// The light's stretches as an observer with a stopwatch sees them: [start, end) of each run of
// light and of darkness over [0, span), sampled every step_s.
struct Stretch {
  bool on;
  double start_s, end_s;
  double length_s() const { return end_s - start_s; }
};

constexpr double kStep_s = 1e-3;

std::vector<Stretch> observe(const LightCharacter& light, double span_s) {
  std::vector<Stretch> runs;
  const int samples = static_cast<int>(std::lround(span_s / kStep_s));
  for (int i = 0; i < samples; ++i) {
    // Mid-step samples: never on a boundary of the character's stretches.
    const double t_s = (i + 0.5) * kStep_s;
    const bool on = light.isOn(t_s);
    if (runs.empty() || runs.back().on != on) runs.push_back({on, i * kStep_s, i * kStep_s});
    runs.back().end_s = (i + 1) * kStep_s;
  }
  return runs;
}

// The runs of one period starting at t = 0 (the first flash, or an occulting light's eclipse).
std::vector<Stretch> onePeriod(const LightCharacter& light) { return observe(light, light.period_s()); }

std::vector<double> lengths(const std::vector<Stretch>& runs, bool on) {
  std::vector<double> out;
  for (const Stretch& run : runs)
    if (run.on == on) out.push_back(run.length_s());
  return out;
}

double total(const std::vector<double>& values) {
  double sum = 0.0;
  for (const double v : values) sum += v;
  return sum;
}

void expectLengths(const std::vector<double>& actual, const std::vector<double>& expected, const std::string& what) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  for (std::size_t i = 0; i < actual.size(); ++i) EXPECT_NEAR(actual[i], expected[i], 1.5 * kStep_s) << what << " " << i;
}

// IHO S-32, flashing (and quick, very quick, long-flashing, Morse): every flash is shorter than
// the eclipse that follows it, and the light in a period clearly less than the darkness.
void expectFlashingClass(const std::vector<Stretch>& period, const std::string& what) {
  for (std::size_t i = 0; i + 1 < period.size(); ++i) {
    if (period[i].on) {
      EXPECT_LT(period[i].length_s(), period[i + 1].length_s()) << what << ": flash " << i;
    }
  }
  EXPECT_LT(total(lengths(period, true)), total(lengths(period, false))) << what;
}

TEST(LightCharacter, FixedIsAlwaysOn) {
  const LightCharacter fixed = LightCharacter::parse("F");
  EXPECT_TRUE(fixed.fixed());
  EXPECT_EQ(fixed.period_s(), 0.0);
  for (const double t_s : {-1e6, -3.2, 0.0, 0.25, 17.0, 1e9}) EXPECT_TRUE(fixed.isOn(t_s)) << t_s;
  EXPECT_TRUE(LightCharacter().isOn(5.0)) << "the default is fixed";
}

TEST(LightCharacter, FlashingShowsOneHalfSecondFlashAPeriod) {
  const LightCharacter light = LightCharacter::parse("Fl 5s");
  EXPECT_EQ(light.period_s(), 5.0);
  const std::vector<Stretch> period = onePeriod(light);
  ASSERT_TRUE(period.front().on) << "the period starts with its flash";
  expectLengths(lengths(period, true), {0.5}, "flash");
  expectLengths(lengths(period, false), {4.5}, "eclipse");
  expectFlashingClass(period, "Fl 5s");
  // The same light written as a group of one.
  const LightCharacter groupOfOne = LightCharacter::parse("Fl(1) 5s");
  for (double t_s = 0.0; t_s < 10.0; t_s += 0.01) EXPECT_EQ(groupOfOne.isOn(t_s), light.isOn(t_s)) << t_s;
  // Half-open stretches: on at the flash's start, off at its end.
  EXPECT_TRUE(light.isOn(0.0));
  EXPECT_TRUE(light.isOn(0.4999));
  EXPECT_FALSE(light.isOn(0.5));
  EXPECT_TRUE(light.isOn(5.0));
}

TEST(LightCharacter, GroupFlashingSeparatesItsFlashesAndClosesTheGroupWithALongerEclipse) {
  for (const auto& [notation, n, period_s] : {std::tuple{"Fl(2) 10s", 2, 10.0}, std::tuple{"Fl(3) 15s", 3, 15.0},
                                              std::tuple{"Fl(4)12s", 4, 12.0}}) {
    const LightCharacter light = LightCharacter::parse(notation);
    EXPECT_EQ(light.period_s(), period_s) << notation;
    const std::vector<Stretch> period = onePeriod(light);
    const std::vector<double> flashes = lengths(period, true), eclipses = lengths(period, false);
    expectLengths(flashes, std::vector<double>(static_cast<std::size_t>(n), 0.5), notation);
    ASSERT_EQ(eclipses.size(), static_cast<std::size_t>(n)) << notation;
    for (int i = 0; i + 1 < n; ++i) EXPECT_NEAR(eclipses[static_cast<std::size_t>(i)], 1.0, 1.5 * kStep_s) << notation;
    // The eclipse after the group at least twice those inside it: the group reads as one.
    EXPECT_GE(eclipses.back(), 2.0 * 1.0) << notation;
    EXPECT_NEAR(total(flashes) + total(eclipses), period_s, 1e-9) << notation;
    expectFlashingClass(period, notation);
  }
}

TEST(LightCharacter, LongFlashLastsTwoSeconds) {
  const std::vector<Stretch> period = onePeriod(LightCharacter::parse("LFl 10s"));
  // S-32: a long flash lasts not less than 2 s.
  expectLengths(lengths(period, true), {2.0}, "long flash");
  expectLengths(lengths(period, false), {8.0}, "eclipse");
  expectFlashingClass(period, "LFl 10s");
}

TEST(LightCharacter, QuickAndVeryQuickFlashAtTheirRates) {
  // S-32: quick, 50 to 79 flashes a minute; very quick, 80 to 159. Here 60 and 120.
  for (const auto& [notation, perMinute, flash_s] : {std::tuple{"Q", 60, 0.3}, std::tuple{"VQ", 120, 0.2}}) {
    const LightCharacter light = LightCharacter::parse(notation);
    const std::vector<Stretch> minute = observe(light, 60.0);
    const std::vector<double> flashes = lengths(minute, true);
    EXPECT_EQ(static_cast<int>(flashes.size()), perMinute) << notation;
    EXPECT_GE(perMinute, std::string(notation) == "Q" ? 50 : 80);
    EXPECT_LT(perMinute, std::string(notation) == "Q" ? 80 : 160);
    for (const double f : flashes) EXPECT_NEAR(f, flash_s, 1.5 * kStep_s) << notation;
    expectFlashingClass(minute, notation);
  }
}

TEST(LightCharacter, GroupQuickKeepsTheQuickRateWithinItsGroup) {
  // The east cardinal mark's Q(3) 10s and VQ(3) 5s.
  for (const auto& [notation, cycle_s] : {std::pair{"Q(3) 10s", 1.0}, std::pair{"VQ(3) 5s", 0.5}}) {
    const std::vector<Stretch> period = onePeriod(LightCharacter::parse(notation));
    ASSERT_EQ(lengths(period, true).size(), 3u) << notation;
    // Flash to flash, the quick rate's cycle.
    EXPECT_NEAR(period[2].start_s - period[0].start_s, cycle_s, 1.5 * kStep_s) << notation;
    EXPECT_NEAR(period[4].start_s - period[2].start_s, cycle_s, 1.5 * kStep_s) << notation;
    expectFlashingClass(period, notation);
  }
}

TEST(LightCharacter, IsophaseIsHalfLightHalfDark) {
  const std::vector<Stretch> period = onePeriod(LightCharacter::parse("Iso 4s"));
  expectLengths(lengths(period, true), {2.0}, "light");
  expectLengths(lengths(period, false), {2.0}, "dark");
}

TEST(LightCharacter, OccultingIsLitLongerThanDark) {
  for (const auto& [notation, n] : {std::pair{"Oc 4s", 1}, std::pair{"Oc(2) 8s", 2}, std::pair{"Oc(3) 12s", 3}}) {
    const LightCharacter light = LightCharacter::parse(notation);
    const std::vector<Stretch> period = onePeriod(light);
    ASSERT_FALSE(period.front().on) << notation << ": the period starts with its eclipse";
    const std::vector<double> eclipses = lengths(period, false), lights = lengths(period, true);
    expectLengths(eclipses, std::vector<double>(static_cast<std::size_t>(n), 1.0), notation);
    // S-32: the light clearly longer than the darkness, every eclipse shorter than the light after it.
    EXPECT_GT(total(lights), total(eclipses)) << notation;
    for (std::size_t i = 0; i + 1 < period.size(); ++i) {
      if (!period[i].on) {
        EXPECT_LT(period[i].length_s(), period[i + 1].length_s()) << notation;
      }
    }
  }
}

TEST(LightCharacter, MorseSpellsItsLetter) {
  // A (.-): a dot of 0.5 s, 0.5 s, a dash of 1.5 s, the rest of the 6 s dark.
  const std::vector<Stretch> a = onePeriod(LightCharacter::parse("Mo(A) 6s"));
  expectLengths(lengths(a, true), {0.5, 1.5}, "Mo(A)");
  expectLengths(lengths(a, false), {0.5, 3.5}, "Mo(A)");
  // U (..-) and D (-..): the order of dots and dashes.
  expectLengths(lengths(onePeriod(LightCharacter::parse("Mo(U) 15s")), true), {0.5, 0.5, 1.5}, "Mo(U)");
  expectLengths(lengths(onePeriod(LightCharacter::parse("Mo(D) 10s")), true), {1.5, 0.5, 0.5}, "Mo(D)");
}

TEST(LightCharacter, RepeatsEveryPeriodAtAnyTime) {
  for (const char* notation : {"Fl(2) 10s", "Oc 4s", "Iso 6s", "VQ", "Mo(A) 8s", "LFl 10s"}) {
    const LightCharacter light = LightCharacter::parse(notation);
    const double period_s = light.period_s();
    for (double t_s = 0.0005; t_s < period_s; t_s += 0.013) {
      for (const int k : {-7, -1, 1, 3, 1000})
        EXPECT_EQ(light.isOn(t_s + k * period_s), light.isOn(t_s)) << notation << " at " << t_s;
    }
  }
}

TEST(LightCharacter, ShortestPeriodsThatHoldTheirRhythm) {
  // The eclipse after a flash at least twice the flash; after a group, twice the longest
  // interval in it.
  const std::pair<const char*, const char*> cases[] = {{"Fl 1.5s", "Fl 1.4s"},      {"Fl(2) 4s", "Fl(2) 3.9s"},
                                                        {"LFl 6s", "LFl 5s"},        {"Oc 3s", "Oc 2.5s"},
                                                        {"Mo(A) 5.5s", "Mo(A) 5s"}, {"Iso 1s", "Iso 0.8s"}};
  for (const auto& [shortest, tooShort] : cases) {
    EXPECT_NO_THROW(LightCharacter::parse(shortest)) << shortest;
    EXPECT_THROW(LightCharacter::parse(tooShort), LightCharacterError) << tooShort;
  }
}

std::string refusal(const std::string& notation) {
  try {
    LightCharacter::parse(notation);
  } catch (const LightCharacterError& error) {
    return error.what();
  }
  return "accepted";
}

TEST(LightCharacter, RefusalsSayWhatWasExpected) {
  const std::string expected = "expected a light character in IALA notation: F, Fl T, Fl(n) T, LFl T, Q, Q(n) T, VQ, "
                               "VQ(n) T, Iso T, Oc T, Oc(n) T or Mo(X) T, with n from 1 to 9, X a letter and T the "
                               "period in seconds ('Fl(2) 10s'), found ";
  const struct {
    const char* notation;
    const char* why;
  } cases[] = {
      {"", "'' (it does not start with a class (F, Fl, LFl, Q, VQ, Iso, Oc or Mo))"},
      {"Flash 5s", "'Flash 5s' ('Flash' is none of the classes F, Fl, LFl, Q, VQ, Iso, Oc and Mo)"},
      {"FL 5s", "'FL 5s' ('FL' is no class (did you mean 'Fl'?))"},
      {"Fl", "'Fl' (Fl needs its period, as in 'Fl 10s')"},
      {" Fl(2) ", "' Fl(2) ' (Fl(2) needs its period, as in 'Fl(2) 10s')"},
      {"Fl 5", "'Fl 5' (expected the period after 'Fl' as a number of seconds and 's', as in '10s', found '5')"},
      {"Fl 1,5s", "'Fl 1,5s' (expected the period after 'Fl' as a number of seconds and 's', as in '10s', found '1,5s')"},
      {"Fl 5s x", "'Fl 5s x' (unexpected 'x' after the period)"},
      {"Fl(0) 5s", "'Fl(0) 5s' (expected a group of 1 to 9 in 'Fl(n)', found '(0)')"},
      {"Fl(10) 30s", "'Fl(10) 30s' (expected a group of 1 to 9 in 'Fl(n)', found '(10)')"},
      {"Fl(2 10s", "'Fl(2 10s' (the '(' is not closed)"},
      {"Iso(2) 4s", "'Iso(2) 4s' ('Iso' takes no group)"},
      {"F 5s", "'F 5s' (a fixed light has no period)"},
      {"Q 1s", "'Q 1s' (a continuous Q flashes 60 times a minute and has no period; a group of them is Q(n) T)"},
      {"Mo 6s", "'Mo 6s' ('Mo' needs its letter, as in 'Mo(A) 6s')"},
      {"Mo(a) 6s", "'Mo(a) 6s' (expected one capital letter A to Z in 'Mo(X)', found '(a)')"},
  };
  for (const auto& [notation, why] : cases) EXPECT_EQ(refusal(notation), expected + why) << notation;
}

TEST(LightCharacter, PeriodsTooShortSayTheLeastThatWouldDo) {
  EXPECT_EQ(refusal("Fl(3) 4s"),
            "'Fl(3) 4s': its 3 flashes of 0.5 s with 1 s between them take 3.5 s, and the eclipse after them must be at "
            "least 2 s (twice the longest interval among them): expected a period of at least 5.5 s, found 4 s");
  EXPECT_EQ(refusal("LFl 5s"),
            "'LFl 5s': its flash of 2 s needs an eclipse of at least 4 s after it (twice its length): expected a period "
            "of at least 6 s, found 5 s");
  EXPECT_EQ(refusal("Oc(2) 6s"),
            "'Oc(2) 6s': its 2 eclipses of 1 s with 2 s of light between them take 4 s, and the light after them must "
            "be at least 4 s (twice the longest interval among them): expected a period of at least 8 s, found 6 s");
  EXPECT_EQ(refusal("Iso 0.5s"),
            "'Iso 0.5s': expected an isophase period of at least 1 s (each half at least a flash), found 0.5 s");
  EXPECT_EQ(refusal("Fl 0s"), "'Fl 0s': expected a period > 0 s");
}

}  // namespace
}  // namespace buoysim
