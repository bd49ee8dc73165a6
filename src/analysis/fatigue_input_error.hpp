// The error the fatigue functions (rainflow, T-N curves, Miner damage) throw for a value they
// cannot use: a slope M or a constant K that is not positive, a breaking strength that is not
// positive, a sample that is not finite. It names the quantity, so that the assessment file's
// reader can point at the key that gave it (file:line:col) without parsing the message.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace buoysim {

class FatigueInputError : public std::invalid_argument {
 public:
  FatigueInputError(std::string quantity, const std::string& message)
      : std::invalid_argument(message), quantity_(std::move(quantity)) {}

  // The quantity at fault as the functions' parameters name it: "M", "K",
  // "breaking_strength_N", "mean_load_ratio", "sample", "duration_s", "hours_per_year".
  const std::string& quantity() const { return quantity_; }

 private:
  std::string quantity_;
};

}  // namespace buoysim
