#include "step_profile.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "core/line/buoy_forces.hpp"
#include "core/line/tension_law.hpp"
#include "core/model/state.hpp"
#include "machine_load.hpp"
#include "measured_run.hpp"

namespace buoysim::bench {

namespace {

// Half-widths of the windows round an event, s.
constexpr std::array<double, 4> kEventWindows_s{1e-3, 5e-3, 20e-3, 100e-3};
// Step-size decades 1e-10 .. 1e1 s; smaller and larger steps join the end ones.
constexpr int kSmallestDecade = -10;
constexpr int kDecades = 12;
constexpr int kTimeSlices = 10;

// One kind of event: how many there were, and the end times of the steps that saw one.
struct EventLog {
  long events = 0;
  std::vector<double> stepTimes_s;

  void record(double t_s, long count) {
    if (count == 0) return;
    events += count;
    stepTimes_s.push_back(t_s);
  }
};

// Per node and element, what changes between two accepted steps.
struct LineCondition {
  std::vector<char> taut;      // per element: carries load (stiffnessTension().taut)
  std::vector<char> virgin;    // per synthetic element: loaded on its virgin curve (strain >= its memory)
  std::vector<char> onBed;     // per line node: in the bed (Z > h, Z down)
  std::vector<char> sliding;   // per line node: on the bed and |v_h| > v_c
  int nodesOnBed = 0;
  int nodesSliding = 0;
  bool draftClamped = false;   // a buoy out of the water (s = 0) or under it (s = H_b), eq. 26
};

class StepObserver {
 public:
  StepObserver(const Model& model, const StaticsResult& statics)
      : model_(model),
        previousTime_s_(statics.state.time_s),
        maxStrain_(statics.state.maxStrain),
        elementSwitches_(model.elementCount(), 0) {
    condition_ = conditionOf(statics.state.time_s, statics.state.y, statics.frame.elementStrain);
  }

  void operator()(const StepProbe& probe) {
    const double step_s = probe.time_s - previousTime_s_;
    previousTime_s_ = probe.time_s;
    stepEnd_s_.push_back(probe.time_s);
    stepLargestStrain_.push_back(*std::max_element(probe.strain.begin(), probe.strain.end()));
    const int decade = std::clamp(static_cast<int>(std::floor(std::log10(step_s))), kSmallestDecade,
                                  kSmallestDecade + kDecades - 1);
    ++decadeSteps_[decade - kSmallestDecade];
    decadeTime_s_[decade - kSmallestDecade] += step_s;

    const LineCondition now = conditionOf(probe.time_s, probe.y, probe.strain);
    long switches = 0, contacts = 0, slides = 0, hysteresis = 0;
    for (std::size_t e = 0; e < now.taut.size(); ++e) {
      if (now.taut[e] != condition_.taut[e]) {
        ++switches;
        ++elementSwitches_[e];
        if (nodeOnBed(now, static_cast<int>(e)) && nodeOnBed(now, static_cast<int>(e) + 1)) ++switchesOnBed_;
      }
      hysteresis += now.virgin[e] != condition_.virgin[e] ? 1 : 0;
    }
    // The memory the next step is integrated with (simulation.cpp: updated on accepted steps).
    for (std::size_t e = 0; e < maxStrain_.size(); ++e) maxStrain_[e] = std::max(maxStrain_[e], probe.strain[e]);
    for (std::size_t i = 0; i < now.onBed.size(); ++i) {
      contacts += now.onBed[i] != condition_.onBed[i] ? 1 : 0;
      slides += now.sliding[i] != condition_.sliding[i] ? 1 : 0;
    }
    slackTaut_.record(probe.time_s, switches);
    bedContact_.record(probe.time_s, contacts);
    friction_.record(probe.time_s, slides);
    hysteresis_.record(probe.time_s, hysteresis);
    draft_.record(probe.time_s, now.draftClamped != condition_.draftClamped ? 1 : 0);
    nodesOnBed_.add(now.nodesOnBed);
    nodesSliding_.add(now.nodesSliding);
    condition_ = now;
  }

  void print(const SceneDef& scene, const MeasuredRun& run, double start_s) const;

 private:
  LineCondition conditionOf(double t_s, std::span<const double> y, std::span<const double> strain) const {
    LineCondition c;
    c.taut.resize(strain.size());
    c.virgin.resize(strain.size());
    for (std::size_t e = 0; e < strain.size(); ++e) {
      // Taut as the tension law has it: a chain or wire above zero strain, a rope above the
      // permanent strain of its memory (MODEL.md "Tension laws"), which may be well above 0.
      c.taut[e] = stiffnessTension(elementLaw(model_, static_cast<int>(e)), strain[e], maxStrain_[e]).taut;
      c.virgin[e] = model_.law[e] == TensionLaw::Synthetic && strain[e] > 0.0 && strain[e] >= maxStrain_[e];
    }
    if (!model_.prescribedTop()) {
      const double draft_m = buoyDraft_m(model_, model_.ocean, StateLayout::position(y, 0), t_s);
      c.draftClamped = draft_m <= 0.0 || draft_m >= model_.buoy.height_m;
    }
    // The line's nodes the bed carries (seabed_contact.cpp): a prescribed top's node 0 is not one.
    const int first = model_.firstFreeNode(), last = model_.elementCount();
    c.onBed.assign(static_cast<std::size_t>(last - first), 0);
    c.sliding.assign(c.onBed.size(), 0);
    for (int i = first; i < last; ++i) {
      if (!(StateLayout::position(y, i).z() > model_.anchor_m.z())) continue;
      const Vec3 v = StateLayout::velocity(y, i);
      const bool sliding =
          model_.seabedFriction > 0.0 && std::hypot(v.x(), v.y()) > model_.seabedFrictionVelocity_m_s;
      c.onBed[i - first] = 1;
      c.sliding[i - first] = sliding;
      ++c.nodesOnBed;
      c.nodesSliding += sliding ? 1 : 0;
    }
    return c;
  }

  // The anchor (node n) lies on the bed; a prescribed top (node 0) does not.
  bool nodeOnBed(const LineCondition& c, int node) const {
    if (node == model_.elementCount()) return true;
    return node >= model_.firstFreeNode() && c.onBed[static_cast<std::size_t>(node - model_.firstFreeNode())];
  }

  void printEvents(const char* kind, const EventLog& log, double start_s, double end_s) const;
  void printErrorLeaders(const std::vector<long>& leaderSteps) const;

  const Model& model_;
  double previousTime_s_;
  LineCondition condition_;
  std::vector<double> stepEnd_s_;
  std::vector<double> stepLargestStrain_;  // the largest element strain at each step's end
  std::array<long, kDecades> decadeSteps_{};
  std::array<double, kDecades> decadeTime_s_{};
  std::vector<double> maxStrain_;  // the hysteresis memory, as the run keeps it
  std::vector<long> elementSwitches_;
  EventLog slackTaut_, bedContact_, friction_, hysteresis_, draft_;
  long switchesOnBed_ = 0;  // of an element with both ends on the bed
  RunningStatistics nodesOnBed_, nodesSliding_;
};

// The length of the union of [t - w, t + w] over the sorted times, inside [start, end].
double coveredTime_s(const std::vector<double>& times_s, double halfWidth_s, double start_s, double end_s) {
  double covered_s = 0.0, reach_s = start_s;
  for (double t : times_s) {
    const double from_s = std::max(t - halfWidth_s, reach_s), to_s = std::min(t + halfWidth_s, end_s);
    if (to_s > from_s) covered_s += to_s - from_s;
    reach_s = std::max(reach_s, to_s);
  }
  return covered_s;
}

void StepObserver::printEvents(const char* kind, const EventLog& log, double start_s, double end_s) const {
  const double steps = static_cast<double>(stepEnd_s_.size());
  fmt::print("  {}: {} in {} steps ({:.2f} % of the steps)\n", kind, log.events, log.stepTimes_s.size(),
             100.0 * static_cast<double>(log.stepTimes_s.size()) / steps);
  if (log.stepTimes_s.empty()) return;
  for (double w : kEventWindows_s) {
    // The steps whose end lies within w of a step that saw an event (the times are sorted).
    long near = 0;
    for (double t : stepEnd_s_) {
      const auto next = std::lower_bound(log.stepTimes_s.begin(), log.stepTimes_s.end(), t - w);
      near += next != log.stepTimes_s.end() && *next <= t + w ? 1 : 0;
    }
    // Steps crowd round the events where their share exceeds the share of the time.
    const double stepShare = static_cast<double>(near) / steps;
    const double timeShare = coveredTime_s(log.stepTimes_s, w, start_s, end_s) / (end_s - start_s);
    fmt::print("      within +-{:5.0f} ms of one: {:6.2f} % of the steps, in {:6.2f} % of the run's time ({:.2f}x the "
               "mean density of steps)\n",
               1e3 * w, 100.0 * stepShare, 100.0 * timeShare, stepShare / timeShare);
  }
}

// What the step control resolves: the state component whose weighted local error led each
// accepted step (IntegratorStats::errorLeaderSteps), by kind of component and along the line.
void StepObserver::printErrorLeaders(const std::vector<long>& leaderSteps) const {
  const long total = std::accumulate(leaderSteps.begin(), leaderSteps.end(), 0L);
  if (total == 0) {
    fmt::print("  the local error's largest component: not recorded (BDF only)\n");
    return;
  }
  constexpr int kAlongLine = 5;
  std::array<long, 5> byKind{};  // horizontal, vertical position; horizontal, vertical velocity; a spar's attitude
  std::array<long, kAlongLine> byArc{};
  const int offset = model_.lineStateOffset(), nodes = model_.freeNodeCount();
  for (std::size_t m = 0; m < leaderSteps.size(); ++m) {
    const long steps = leaderSteps[m];
    if (steps == 0) continue;
    if (static_cast<int>(m) < offset) {
      byKind[4] += steps;
      continue;
    }
    const int node = (static_cast<int>(m) - offset) / StateLayout::kPerNode;
    const int c = (static_cast<int>(m) - offset) % StateLayout::kPerNode;
    const bool velocity = c >= StateLayout::kVX, vertical = c == StateLayout::kZ || c == StateLayout::kVZ;
    byKind[(velocity ? 2 : 0) + (vertical ? 1 : 0)] += steps;
    byArc[std::min(kAlongLine - 1, node * kAlongLine / std::max(1, nodes))] += steps;
  }
  const auto share = [&](long steps) { return 100.0 * static_cast<double>(steps) / static_cast<double>(total); };
  fmt::print("  the local error's largest component after each accepted step: horizontal velocities {:.1f} %, vertical "
             "velocities {:.1f} %, horizontal positions {:.1f} %, vertical positions {:.1f} %{}\n",
             share(byKind[2]), share(byKind[3]), share(byKind[0]), share(byKind[1]),
             offset > 0 ? fmt::format(", the spar's attitude {:.1f} %", share(byKind[4])) : std::string());
  fmt::print("      along the line (free nodes from the top, in fifths):");
  for (int k = 0; k < kAlongLine; ++k) fmt::print(" {:.1f} %", share(byArc[k]));
  fmt::print("\n");
}

void StepObserver::print(const SceneDef& scene, const MeasuredRun& run, double start_s) const {
  const IntegratorStats& s = run.integrator;
  const double end_s = run.simulated_s, simulated_s = end_s - start_s;
  const auto accepted = static_cast<double>(s.acceptedSteps);
  const double attempts = accepted + static_cast<double>(s.rejectedSteps);
  fmt::print("  {} at t = {:.3f} s{}{}\n", toString(run.status), end_s, run.failure.empty() ? "" : ": ", run.failure);
  if (run.completed())
    fmt::print("  RTF {:.2f} (cpu {:.2f}), wall {:.2f} s (with the observer's bookkeeping)\n", run.wallRealTimeFactor(),
               run.cpuRealTimeFactor(), run.wall_s);
  fmt::print("  accepted steps {} ({:.0f} per simulated s, mean step {:.3e} s); rejected {} ({:.2f} % of the attempts)\n",
             s.acceptedSteps, accepted / simulated_s, simulated_s / accepted, s.rejectedSteps,
             100.0 * static_cast<double>(s.rejectedSteps) / attempts);
  fmt::print("  Newton iterations {} ({:.2f} per attempt); Jacobians {} (one per {:.1f} accepted steps); f-evals {}\n",
             s.linearSolves, static_cast<double>(s.linearSolves) / attempts, s.jacobianEvaluations,
             accepted / static_cast<double>(std::max(1L, s.jacobianEvaluations)), s.rhsEvaluations);
  fmt::print("  rejected by the error test {}, by Newton's iteration {} (Newton convergence failures {}, with those a "
             "fresh Jacobian recovered at the same step); order changes: not observed\n",
             s.errorTestFailures, s.nonlinearSolveFailures, s.newtonConvergenceFailures);
  printErrorLeaders(s.errorLeaderSteps);
  // A fixed-step code at the axial CFL limit of the stiffest element, for scale.
  double cflStep_s = 0.0;
  for (int e = 0; e < model_.elementCount(); ++e) {
    if (model_.law[e] != TensionLaw::Linear || !(model_.axialStiffness_N[e] > 0.0)) continue;
    const double massPerLength_kg_m =
        scene.model.line.segments[static_cast<std::size_t>(model_.segmentIndex[e])].mass_per_length_kg_m;
    const double travel_s = model_.restLength_m[e] * std::sqrt(massPerLength_kg_m / model_.axialStiffness_N[e]);
    cflStep_s = cflStep_s == 0.0 ? travel_s : std::min(cflStep_s, travel_s);
  }
  if (cflStep_s > 0.0)
    fmt::print("  axial wave crossing an element (L0 sqrt(m/EA)): {:.3e} s, {:.0f} steps per simulated s at that CFL\n",
               cflStep_s, 1.0 / cflStep_s);

  fmt::print("  step sizes (accepted steps by decade):\n");
  for (int d = 0; d < kDecades; ++d) {
    if (decadeSteps_[d] == 0) continue;
    fmt::print("    [1e{:+03d}, 1e{:+03d}) s  {:9d} steps  {:6.2f} % of the steps, {:6.2f} % of the time\n",
               kSmallestDecade + d, kSmallestDecade + d + 1, decadeSteps_[d],
               100.0 * static_cast<double>(decadeSteps_[d]) / accepted, 100.0 * decadeTime_s_[d] / simulated_s);
  }
  fmt::print("  steps over the run, with the largest element strain and the slack <-> taut switches in each slice:\n");
  for (int k = 0; k < kTimeSlices; ++k) {
    const double from_s = start_s + k * simulated_s / kTimeSlices, to_s = start_s + (k + 1) * simulated_s / kTimeSlices;
    const auto first = std::upper_bound(stepEnd_s_.begin(), stepEnd_s_.end(), from_s);
    const auto past = std::upper_bound(stepEnd_s_.begin(), stepEnd_s_.end(), to_s);
    const auto begin = stepLargestStrain_.begin() + (first - stepEnd_s_.begin());
    const auto end = stepLargestStrain_.begin() + (past - stepEnd_s_.begin());
    const auto switches = std::upper_bound(slackTaut_.stepTimes_s.begin(), slackTaut_.stepTimes_s.end(), to_s) -
                          std::upper_bound(slackTaut_.stepTimes_s.begin(), slackTaut_.stepTimes_s.end(), from_s);
    fmt::print("    t = {:7.2f}-{:7.2f} s  {:8d} steps  strain up to {:.4f}  {:6d} steps with a switch\n", from_s, to_s,
               past - first, begin == end ? 0.0 : *std::max_element(begin, end), switches);
  }

  fmt::print("  nodes on the seabed (Z > h) after a step: mean {:.1f}, {:.0f} to {:.0f} of {} line nodes; sliding "
             "faster than v_c = {:g} m/s: mean {:.1f}, {:.0f} to {:.0f}{}\n",
             nodesOnBed_.mean(), nodesOnBed_.min(), nodesOnBed_.max(), condition_.onBed.size(),
             model_.seabedFrictionVelocity_m_s, nodesSliding_.mean(), nodesSliding_.min(), nodesSliding_.max(),
             model_.seabedFriction > 0.0 ? "" : " (no friction)");
  printEvents("element slack <-> taut switches", slackTaut_, start_s, end_s);
  if (slackTaut_.events > 0)
    fmt::print("      of the switches, {} ({:.1f} %) of elements lying on the bed (both ends Z > h, or the anchor)\n",
               switchesOnBed_, 100.0 * static_cast<double>(switchesOnBed_) / static_cast<double>(slackTaut_.events));
  printEvents("node touch-downs and lift-offs", bedContact_, start_s, end_s);
  printEvents("nodes crossing v_c on the bed", friction_, start_s, end_s);
  printEvents("synthetic elements between virgin curve and reload line", hysteresis_, start_s, end_s);
  if (!model_.prescribedTop()) printEvents("buoy draft reaching or leaving 0 or H_b", draft_, start_s, end_s);

  std::vector<int> order(elementSwitches_.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return elementSwitches_[a] > elementSwitches_[b]; });
  const long switching = std::count_if(elementSwitches_.begin(), elementSwitches_.end(), [](long c) { return c > 0; });
  fmt::print("  elements that switched: {} of {}; the most:", switching, elementSwitches_.size());
  for (std::size_t k = 0; k < std::min<std::size_t>(5, order.size()) && elementSwitches_[order[k]] > 0; ++k) {
    const int e = order[k];
    fmt::print(" e{} ({:.1f} m from the top) {}", e, model_.arcStart_m[e] + 0.5 * model_.restLength_m[e],
               elementSwitches_[e]);
  }
  fmt::print("\n");
}

}  // namespace

void printStepProfile(const SceneDef& scene) {
  const Model model(scene.model);
  const StaticsResult statics = solveStatics(model);
  const IntegratorDef& integrator = scene.simulation.integrator;
  fmt::print("step profile of '{}': {} elements, {} rtol {:.0e} atol {:.0e}, {:g} s (load {} at the start){}\n",
             scene.name, model.elementCount(), toString(integrator.method), integrator.rtol, integrator.atol,
             scene.simulation.duration_s, loadAverageText(), statics.converged ? "" : "; statics NOT converged");
  StepObserver observer(model, statics);
  SimulationHooks hooks;
  hooks.onAcceptedStep = [&observer](const StepProbe& probe) { observer(probe); };
  hooks.recordErrorLeaders = true;
  const MeasuredRun run = measureRun(model, statics, scene.simulation, hooks);
  observer.print(scene, run, statics.state.time_s);
  fmt::print("  load {} at the end\n", loadAverageText());
}

}  // namespace buoysim::bench
