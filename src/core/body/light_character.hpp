// A lantern's rhythm: its light character as the charts write it, and whether it shows at a
// time. The classes are IALA's (Recommendation E-110, "Rhythmic characters of lights on aids
// to navigation") with the IHO's definitions (S-32): flashing, a light whose total duration is
// clearly shorter than the darkness; long-flashing, a flash of at least 2 s; quick, 50 to 79
// flashes a minute (usually 50 or 60); very quick, 80 to 159 (usually 100 or 120); isophase,
// light and darkness equal; occulting, the light clearly longer than the darkness. The subset
// read (buoy.light.character):
//   F              fixed: always on
//   Fl T, Fl(n) T  one flash, or a group of n, every T seconds ("Fl 5s", "Fl(2) 10s")
//   LFl T          one long flash every T (also LFl(n) T)
//   Q, VQ          continuous quick (60 a minute) and very quick (120 a minute)
//   Q(n) T, VQ(n) T  a group of n quick flashes every T (the cardinal marks' "Q(3) 10s")
//   Iso T          isophase: light for T/2, dark for T/2
//   Oc T, Oc(n) T  one eclipse, or a group of n, every T, in light
//   Mo(X) T        the Morse code of the letter X (A to Z) every T ("Mo(A) 6s", safe water)
// with n from 1 to 9 and T written as a number and 's' ("10s", "2.5s").
//
// The notation gives the period only; the lengths within it are this file's choices:
//   - a flash lasts 0.5 s (Fl: "Fl 5s" is then 0.5 s on, 4.5 s off, the lantern makers' usual
//     10 % duty cycle; longer than the 0.3 s they give as the shortest flash of a minor light),
//     a long flash 2 s (S-32's least), a quick flash 0.3 s in its 1 s (60 a minute), a very quick
//     one 0.2 s in its 0.5 s (120 a minute): every flash is shorter than the eclipse after it;
//   - within a group the eclipse between flashes is twice the flash (1 s for Fl), so that the
//     flashes are told apart; an occulting light's eclipse lasts 1 s, with 2 s of light between
//     the eclipses of a group;
//   - Morse: a dot of 0.5 s, a dash of 1.5 s (three dots, as in the code), 0.5 s between them;
//   - the interval that closes the period (the eclipse after the last flash, the light after the
//     last eclipse) must be at least twice the longest interval before it, so that a single
//     flash is clearly shorter than its eclipse and a group reads as one: "Fl(2) 3s" is refused
//     (its two flashes take 2 s, and 1 s of darkness does not close them), "Fl(2) 4s" is the
//     shortest group of two;
//   - an isophase period is at least 1 s (each half at least a flash).
// Each period starts with its first flash (an occulting light's with its first eclipse) at
// t = 0, and repeats for negative times too.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace buoysim {

// A notation that is not one of the characters above, or whose period cannot hold its rhythm;
// what() says what was expected and what was found.
class LightCharacterError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class LightCharacter {
 public:
  // One stretch of a period: lit or dark, until end_s after the period's start.
  struct Interval {
    bool on = true;
    double end_s = 0.0;
  };

  LightCharacter() = default;  // fixed
  // Throws LightCharacterError.
  static LightCharacter parse(std::string_view notation);

  bool isOn(double t_s) const;
  bool fixed() const { return intervals_.empty(); }
  double period_s() const { return intervals_.empty() ? 0.0 : intervals_.back().end_s; }
  // One period's stretches in order, alternating lit and dark; empty for a fixed light.
  const std::vector<Interval>& intervals() const { return intervals_; }

 private:
  std::vector<Interval> intervals_;
};

}  // namespace buoysim
