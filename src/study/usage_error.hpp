// Bad input that is not inside a scene file: an output folder that holds another run's
// outputs, options that contradict each other, a malformed test hook. main() turns it into
// "buoysim: error: <message>" and exit code 2, like a scene error.
#pragma once

#include <stdexcept>

namespace buoysim::study {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace buoysim::study
