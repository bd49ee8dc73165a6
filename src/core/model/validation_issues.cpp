#include "core/model/validation_issues.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <iterator>

namespace buoysim {

std::string number(double value) {
  std::array<char, 32> text{};
  const auto result = std::to_chars(text.data(), text.data() + text.size(), value);
  return std::string(text.data(), result.ptr);
}

std::string approx(double value) {
  std::array<char, 32> text{};
  const auto result = std::to_chars(text.data(), text.data() + text.size(), value,
                                    std::chars_format::general, 4);
  return std::string(text.data(), result.ptr);
}

void IssueList::add(FieldRef field, std::string message, const std::vector<FieldRef>& dependsOn) {
  std::vector<std::string> dependencies;
  dependencies.reserve(dependsOn.size());
  for (const FieldRef& other : dependsOn) dependencies.push_back(keyPathOf_(other));
  issues_.push_back({keyPathOf_(field), std::move(message), std::move(dependencies)});
}

void IssueList::append(std::vector<DefIssue> more) {
  issues_.insert(issues_.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
}

bool IssueList::finite(const double& member) {
  if (std::isfinite(member)) return true;
  add(fieldRef(member), "expected a finite number, found " + number(member));
  return false;
}

bool IssueList::positive(const double& member) {
  if (!finite(member)) return false;
  if (member > 0.0) return true;
  add(fieldRef(member), "expected a value > 0, found " + number(member));
  return false;
}

bool IssueList::nonNegative(const double& member) {
  if (!finite(member)) return false;
  if (member >= 0.0) return true;
  add(fieldRef(member), "expected a value >= 0, found " + number(member));
  return false;
}

std::string keyPathOfMember(const ModelDef& def, FieldRef member) { return requireKeyPathIn(def, member); }

std::string keyPathOfMember(const SimulationDef& def, FieldRef member) {
  return requireKeyPathIn(def, member, std::string(kSimulationKey) + ".");
}

}  // namespace buoysim
