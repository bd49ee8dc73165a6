// Uniform random numbers that are the same on every machine (MODEL.md "Irregular seas",
// seeds): std::mt19937_64's output sequence is fixed by the C++ standard, but the standard
// library's distributions are not, so uniforms are made from the generator's bits directly.
#pragma once

#include <cstdint>
#include <random>

namespace buoysim {

class UniformRandom {
 public:
  explicit UniformRandom(std::uint64_t seed) : generator_(seed) {}

  // u = (x >> 11) 2^-53: the top 53 bits of one draw, in [0, 1).
  double next() { return static_cast<double>(generator_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 generator_;
};

}  // namespace buoysim
