#include "study/fit/fit_search.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include <fmt/format.h>
#include <nlopt.hpp>

namespace buoysim::study {

namespace {

// The search coordinates of the start values.
std::vector<double> unitStart(const FitDef& fit) {
  std::vector<double> unit;
  for (const FitParameter& parameter : fit.parameters) unit.push_back(toUnit(parameter, parameter.start));
  return unit;
}

std::vector<double> valuesAt(const FitDef& fit, const std::vector<double>& unit) {
  std::vector<double> values;
  for (std::size_t p = 0; p < fit.parameters.size(); ++p) values.push_back(fromUnit(fit.parameters[p], unit[p]));
  return values;
}

// The violation of the constraints, each relative to its limit: 0 when all hold.
double relativeViolation(const FitDef& fit, const FitScore& score) {
  if (!score.completed) return 1.0;
  double squares = 0.0;
  for (std::size_t k = 0; k < fit.constraints.size(); ++k) {
    const double scale = std::max(std::abs(fit.constraints[k].limit), 1e-12);
    const double violation = std::max(0.0, -score.constraintMargins[k] / scale);
    squares += violation * violation;
  }
  return squares;
}

// An NLopt objective or constraint over one stage. NLopt swallows what a callback throws,
// so a FitStopped is kept here, the optimiser forced to stop, and the stop rethrown after.
struct StageContext {
  const FitDef* fit = nullptr;
  FitEvaluator* evaluator = nullptr;
  FitFidelity fidelity = FitFidelity::Full;
  std::string stage;
  bool penalise = false;  // constraints as a penalty on the objective (no NLopt constraints)
  double penalty = 0.0;
  nlopt::opt* optimiser = nullptr;
  std::exception_ptr stopped;

  const FitEvaluation* evaluate(unsigned n, const double* x) {
    if (stopped) return nullptr;
    try {
      return &evaluator->evaluate(valuesAt(*fit, std::vector<double>(x, x + n)), fidelity, stage);
    } catch (const FitStopped&) {
      stopped = std::current_exception();
      optimiser->force_stop();
      return nullptr;
    }
  }
};

double stageObjective(unsigned n, const double* x, double* /*gradient*/, void* data) {
  auto& context = *static_cast<StageContext*>(data);
  const FitEvaluation* evaluation = context.evaluate(n, x);
  if (evaluation == nullptr) return kFailedObjective;
  const double objective = evaluation->score.objective;
  return context.penalise ? objective + context.penalty * relativeViolation(*context.fit, evaluation->score) : objective;
}

struct ConstraintContext {
  StageContext* stage = nullptr;
  std::size_t index = 0;
};

// COBYLA's iterates close in on an active constraint from either side; aimed this far (of
// the limit) inside it, its best points also pass the exact check of meetsConstraints.
constexpr double kConstraintInset = 1e-3;

// NLopt's form g(x) <= 0: the constraint's negative margin, relative to its limit.
double stageConstraint(unsigned n, const double* x, double* /*gradient*/, void* data) {
  auto& context = *static_cast<ConstraintContext*>(data);
  const FitEvaluation* evaluation = context.stage->evaluate(n, x);
  if (evaluation == nullptr || !evaluation->score.completed) return 1.0;
  const FitConstraint& constraint = context.stage->fit->constraints[context.index];
  return kConstraintInset -
         evaluation->score.constraintMargins[context.index] / std::max(std::abs(constraint.limit), 1e-12);
}

nlopt::algorithm globalAlgorithm(GlobalAlgorithm algorithm) {
  switch (algorithm) {
    case GlobalAlgorithm::DirectL: return nlopt::GN_DIRECT_L;
    case GlobalAlgorithm::Mlsl: return nlopt::G_MLSL_LDS;
    case GlobalAlgorithm::Isres: return nlopt::GN_ISRES;
    case GlobalAlgorithm::Crs2:
    case GlobalAlgorithm::None: break;
  }
  return nlopt::GN_CRS2_LM;
}

LocalAlgorithm resolvedLocal(const FitDef& fit) {
  if (fit.search.local != LocalAlgorithm::Auto) return fit.search.local;
  return fit.constraints.empty() ? LocalAlgorithm::Bobyqa : LocalAlgorithm::Cobyla;
}

nlopt::algorithm localAlgorithm(LocalAlgorithm algorithm) {
  switch (algorithm) {
    case LocalAlgorithm::NelderMead: return nlopt::LN_NELDERMEAD;
    case LocalAlgorithm::Cobyla: return nlopt::LN_COBYLA;
    case LocalAlgorithm::Sbplx: return nlopt::LN_SBPLX;
    case LocalAlgorithm::Auto:
    case LocalAlgorithm::Bobyqa: break;
  }
  return nlopt::LN_BOBYQA;
}

const char* resultText(nlopt::result result) {
  switch (result) {
    case nlopt::SUCCESS: return "converged";
    case nlopt::STOPVAL_REACHED: return "reached the stop value";
    case nlopt::FTOL_REACHED: return "converged (objective tolerance)";
    case nlopt::XTOL_REACHED: return "converged (parameter tolerance)";
    case nlopt::MAXEVAL_REACHED: return "used its evaluation budget";
    case nlopt::MAXTIME_REACHED: return "used its time budget";
    default: return "stopped";
  }
}

// Runs one NLopt stage from x (updated to the stage's best point); returns what it did.
std::string runStage(nlopt::opt& optimiser, StageContext& context, std::vector<double>& x) {
  context.optimiser = &optimiser;
  optimiser.set_lower_bounds(std::vector<double>(x.size(), 0.0));
  optimiser.set_upper_bounds(std::vector<double>(x.size(), 1.0));
  optimiser.set_min_objective(stageObjective, &context);
  const std::size_t before = context.evaluator->history().size();
  double best = 0.0;
  nlopt::result result = nlopt::FAILURE;
  try {
    result = optimiser.optimize(x, best);
  } catch (const nlopt::forced_stop&) {
    if (context.stopped) std::rethrow_exception(context.stopped);
    throw;
  } catch (const nlopt::roundoff_limited&) {
    result = nlopt::SUCCESS;  // as good as the objective's resolution allows
  }
  if (context.stopped) std::rethrow_exception(context.stopped);
  return fmt::format("{} ({}), {} evaluations, best {:.4f}", optimiser.get_algorithm_name(), resultText(result),
                     context.evaluator->history().size() - before, best);
}

// The best full evaluation: feasible first, then the least violating.
const FitEvaluation* bestFull(const FitDef& fit, const FitEvaluator& evaluator) {
  const FitEvaluation* best = nullptr;
  const auto better = [&](const FitEvaluation& a, const FitEvaluation& b) {
    const bool feasibleA = meetsConstraints(fit, a.score), feasibleB = meetsConstraints(fit, b.score);
    if (feasibleA != feasibleB) return feasibleA;
    if (!feasibleA) {
      const double va = relativeViolation(fit, a.score), vb = relativeViolation(fit, b.score);
      if (va != vb) return va < vb;
    }
    return a.score.objective < b.score.objective;
  };
  for (const FitEvaluation& evaluation : evaluator.history())
    if (evaluation.fidelity == FitFidelity::Full && (best == nullptr || better(evaluation, *best))) best = &evaluation;
  return best;
}

}  // namespace

double toUnit(const FitParameter& parameter, double value) {
  if (parameter.logScale)
    return (std::log(value) - std::log(parameter.lower)) / (std::log(parameter.upper) - std::log(parameter.lower));
  return (value - parameter.lower) / (parameter.upper - parameter.lower);
}

double fromUnit(const FitParameter& parameter, double unit) {
  const double u = std::clamp(unit, 0.0, 1.0);
  if (parameter.logScale)
    return std::exp(std::log(parameter.lower) + u * (std::log(parameter.upper) - std::log(parameter.lower)));
  return parameter.lower + u * (parameter.upper - parameter.lower);
}

PlannedEvaluations plannedSearchEvaluations(const FitDef& fit) {
  const std::size_t global =
      fit.search.global == GlobalAlgorithm::None ? 0 : static_cast<std::size_t>(fit.search.globalEvaluations);
  return {global, 1 + static_cast<std::size_t>(fit.search.localEvaluations) + 2 * fit.parameters.size()};
}

FitSearchResult searchFit(const FitDef& fit, FitEvaluator& evaluator) {
  // NLopt's random numbers (CRS2's population, MLSL's and ISRES' samples) from the fit
  // file's seed: the same search every time, which is what lets a restart use the cache.
  nlopt::srand(fit.search.seed);
  const unsigned n = static_cast<unsigned>(fit.parameters.size());
  FitSearchResult result;
  std::vector<double> x = unitStart(fit);
  result.start = &evaluator.evaluate(valuesAt(fit, x), FitFidelity::Full, "start");

  if (fit.search.global != GlobalAlgorithm::None) {
    nlopt::opt global(globalAlgorithm(fit.search.global), n);
    nlopt::opt mlslLocal(nlopt::LN_BOBYQA, n);
    if (fit.search.global == GlobalAlgorithm::Mlsl) {
      mlslLocal.set_xtol_rel(1e-3);
      mlslLocal.set_maxeval(std::max(10, fit.search.globalEvaluations / 5));
      global.set_local_optimizer(mlslLocal);
    }
    if (fit.search.globalPopulation > 0) global.set_population(static_cast<unsigned>(fit.search.globalPopulation));
    global.set_maxeval(fit.search.globalEvaluations);
    StageContext context{&fit, &evaluator, FitFidelity::Global, "global", true, fit.search.constraintPenalty, nullptr, {}};
    result.globalStage = runStage(global, context, x);
  } else {
    result.globalStage = "none";
  }

  const LocalAlgorithm local = resolvedLocal(fit);
  nlopt::opt refine(localAlgorithm(local), n);
  refine.set_maxeval(fit.search.localEvaluations);
  refine.set_xtol_rel(fit.search.localRelativeTolerance);
  refine.set_initial_step(std::vector<double>(n, fit.search.localInitialStep));
  const bool constrained = local == LocalAlgorithm::Cobyla;
  StageContext context{&fit,         &evaluator, FitFidelity::Full, "local", !constrained, fit.search.constraintPenalty,
                       nullptr,      {}};
  std::vector<ConstraintContext> constraints(fit.constraints.size());
  if (constrained) {
    for (std::size_t k = 0; k < constraints.size(); ++k) {
      constraints[k] = {&context, k};
      refine.add_inequality_constraint(stageConstraint, &constraints[k], 1e-6);
    }
  }
  // From the global stage's best point, kept inside the box as BOBYQA requires.
  for (double& u : x) u = std::clamp(u, 0.0, 1.0);
  result.localStage = runStage(refine, context, x);

  result.best = bestFull(fit, evaluator);
  result.feasible = meetsConstraints(fit, result.best->score);
  return result;
}

}  // namespace buoysim::study
