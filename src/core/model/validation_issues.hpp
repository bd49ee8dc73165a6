// The list the validation of the defs fills (model_validation.cpp, sea_validation.cpp): each
// issue names a def member, whose key path the field tables give (key_paths.hpp).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "core/model/key_paths.hpp"
#include "core/model/model_validation.hpp"

namespace buoysim {

// Shortest text that reads back as the same double ("80", "0.036", "1e+05").
std::string number(double value);
// A derived quantity to four significant digits: enough to act on, short to read.
std::string approx(double value);

class IssueList {
 public:
  // The key path of a member of the def under validation (a logic error when it is none).
  using KeyPathOf = std::function<std::string(FieldRef)>;

  explicit IssueList(KeyPathOf keyPathOf) : keyPathOf_(std::move(keyPathOf)) {}

  void add(FieldRef field, std::string message, const std::vector<FieldRef>& dependsOn = {});

  bool finite(const double& member);
  // Lengths, masses, densities, periods and the like: a zero would divide or vanish.
  bool positive(const double& member);
  // Coefficients that may be switched off with 0 (drag, added mass, damping).
  bool nonNegative(const double& member);

  // Issues found elsewhere (validateModelDef's, for a whole scene), already named.
  void append(std::vector<DefIssue> more);

  std::size_t size() const { return issues_.size(); }
  std::vector<DefIssue> take() { return std::move(issues_); }

 private:
  KeyPathOf keyPathOf_;
  std::vector<DefIssue> issues_;
};

// The key path of a member of def (requireKeyPathIn: a logic error when it is none).
std::string keyPathOfMember(const ModelDef& def, FieldRef member);
std::string keyPathOfMember(const SimulationDef& def, FieldRef member);

}  // namespace buoysim
