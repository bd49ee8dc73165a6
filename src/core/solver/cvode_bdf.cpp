#include "core/solver/cvode_bdf.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_band.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "core/solver/difference_jacobian.hpp"
#include "core/solver/kinematic_block_solver.hpp"
#include "core/solver/kinematic_sunmatrix.hpp"
#include "core/solver/serial_vector_operations.hpp"

#include <algorithm>
#include <limits>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <iomanip>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace buoysim {

namespace {

// RAII owners of the SUNDIALS objects. Declared in creation order in integrate(), so that
// they are destroyed in reverse (CVODE memory first, context last), also when unwinding.
class SundialsContext {
 public:
  SundialsContext() {
    if (SUNContext_Create(nullptr, &context_) != 0 || context_ == nullptr)
      throw std::runtime_error("CVODE BDF: SUNContext_Create failed");
  }
  ~SundialsContext() { SUNContext_Free(&context_); }
  SundialsContext(const SundialsContext&) = delete;
  SundialsContext& operator=(const SundialsContext&) = delete;
  SUNContext get() const { return context_; }

 private:
  SUNContext context_ = nullptr;
};

struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct SolverDeleter {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct CvodeDeleter {
  void operator()(void* memory) const { CVodeFree(&memory); }
};
using VectorHandle = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter>;
using MatrixHandle = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using SolverHandle = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, SolverDeleter>;
using CvodeHandle = std::unique_ptr<void, CvodeDeleter>;

// What the C callbacks share with integrate(): the RHS, the first exception it threw (to be
// rethrown once CVODE has returned) and CVODE's last error message (instead of stderr).
struct CallbackContext {
  const RhsFunction* rhs = nullptr;
  const KinematicJacobianFunction* kinematicJacobian = nullptr;  // nullptr: differences
  size_t dimension = 0;
  const ErrorMeasure* errorMeasure = nullptr;
  long jacobianRhsCalls = 0;
  std::exception_ptr rhsError;
  std::string lastMessage;
};

bool allFinite(const double* v, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

// CVRhsFn. Return codes: 0 ok; > 0 recoverable (CVODE retries with a smaller step);
// < 0 unrecoverable (CVODE stops). Non-finite Newton iterates are recoverable: the RHS may
// throw on them, and they say only that the step was too long.
int cvodeRhs(sunrealtype t_s, N_Vector y, N_Vector ydot, void* userData) {
  auto* context = static_cast<CallbackContext*>(userData);
  const double* yData = N_VGetArrayPointer(y);
  double* dydt = N_VGetArrayPointer(ydot);
  const size_t n = context->dimension;
  if (!allFinite(yData, n)) return 1;
  try {
    (*context->rhs)(t_s, std::span<const double>(yData, n), std::span<double>(dydt, n));
  } catch (...) {
    if (!context->rhsError) context->rhsError = std::current_exception();
    return -1;
  }
  return allFinite(dydt, n) ? 0 : 1;
}

// CVLsJacFn for a second-order block chain, into the KinematicMatrix: the problem's own
// Jacobian, or forward differences of the RHS (differenceKinematicJacobian).
int kinematicJacobian(sunrealtype t_s, N_Vector y, N_Vector fy, SUNMatrix jacobian, void* userData, N_Vector tmp1,
                      N_Vector tmp2, N_Vector) {
  auto* context = static_cast<CallbackContext*>(userData);
  const size_t n = context->dimension;
  const std::span<const double> yData(N_VGetArrayPointer(y), n);
  KinematicMatrix& matrix = kinematicMatrixOf(jacobian);
  try {
    if (context->kinematicJacobian) {
      matrix.setZero();
      matrix.qv = 1.0;  // dq/dt = v
      (*context->kinematicJacobian)(t_s, yData, matrix);
      return 0;
    }
    const bool finite = differenceKinematicJacobian(
        *context->rhs, t_s, yData, std::span<const double>(N_VGetArrayPointer(fy), n), matrix,
        std::span<double>(N_VGetArrayPointer(tmp1), n), std::span<double>(N_VGetArrayPointer(tmp2), n),
        &context->jacobianRhsCalls);
    return finite ? 0 : 1;
  } catch (...) {
    if (!context->rhsError) context->rhsError = std::current_exception();
    return -1;
  }
}

// CVODE measures errors with the vectors' weighted RMS norm, sqrt(1/N sum (v w)^2) over the
// N components. The problem's ErrorMeasure divides by its G groups instead, so the vectors'
// norm operation is replaced (clones of y inherit it). That operation takes no user data:
// integrate() names the measure of the integration running on this thread.
thread_local const ErrorMeasure* tRunningErrorMeasure = nullptr;

sunrealtype groupedWrmsNorm(N_Vector v, N_Vector w) {
  return tRunningErrorMeasure->weightedNorm(N_VGetArrayPointer(v), N_VGetArrayPointer(w));
}

class RunningErrorMeasure {
 public:
  explicit RunningErrorMeasure(const ErrorMeasure& measure) : previous_(tRunningErrorMeasure) {
    tRunningErrorMeasure = &measure;
  }
  ~RunningErrorMeasure() { tRunningErrorMeasure = previous_; }
  RunningErrorMeasure(const RunningErrorMeasure&) = delete;
  RunningErrorMeasure& operator=(const RunningErrorMeasure&) = delete;

 private:
  const ErrorMeasure* previous_;
};

// CVEwtFn: the error weights of the problem's ErrorMeasure.
int errorWeights(N_Vector y, N_Vector ewt, void* userData) {
  const auto* context = static_cast<const CallbackContext*>(userData);
  context->errorMeasure->weights(N_VGetArrayPointer(y), N_VGetArrayPointer(ewt));
  return 0;
}

void cvodeErrorHandler(int errorCode, const char* module, const char* function, char* message,
                       void* userData) {
  if (errorCode == CV_WARNING) return;  // e.g. "t + h = t": the step-size checks report the outcome
  auto* context = static_cast<CallbackContext*>(userData);
  context->lastMessage =
      std::string(module ? module : "") + "::" + (function ? function : "") + ": " + (message ? message : "");
}

std::string flagName(int flag) {
  // SUNDIALS 6 returns a malloc'ed string that the caller frees.
  char* name = CVodeGetReturnFlagName(flag);
  std::string result = name ? name : ("flag " + std::to_string(flag));
  std::free(name);
  return result;
}

std::string formatNumber(double value) {
  std::ostringstream out;
  out << std::setprecision(10) << value;
  return out.str();
}

constexpr const char* kPrefix = "CVODE BDF: ";
// A run whose steps stay below kCollapseFactor x the minimum step for kCollapseSteps steps
// in a row is stopped as collapsed.
constexpr double kCollapseFactor = 1000.0;
constexpr long kCollapseSteps = 1000;

void checkSetup(int flag, const char* call, const CallbackContext& context) {
  if (flag >= 0) return;
  throw std::runtime_error(std::string(kPrefix) + call + " failed with " + flagName(flag) +
                           (context.lastMessage.empty() ? "" : " (" + context.lastMessage + ")"));
}

IntegratorStats readStats(void* memory) {
  long steps = 0, rhsCalls = 0, rhsCallsForJacobian = 0, jacobians = 0, newtonIterations = 0,
       errorTestFails = 0, solveFails = 0, convergenceFails = 0;
  sunrealtype lastStep_s = 0.0;
  CVodeGetNumSteps(memory, &steps);
  CVodeGetNumRhsEvals(memory, &rhsCalls);
  CVodeGetNumLinRhsEvals(memory, &rhsCallsForJacobian);
  CVodeGetNumJacEvals(memory, &jacobians);
  CVodeGetNumNonlinSolvIters(memory, &newtonIterations);  // one linear solve per iteration
  CVodeGetNumErrTestFails(memory, &errorTestFails);
  CVodeGetNumStepSolveFails(memory, &solveFails);
  CVodeGetNumNonlinSolvConvFails(memory, &convergenceFails);
  CVodeGetLastStep(memory, &lastStep_s);
  IntegratorStats stats;
  stats.acceptedSteps = steps;
  stats.rejectedSteps = errorTestFails + solveFails;
  stats.rhsEvaluations = rhsCalls + rhsCallsForJacobian;
  stats.jacobianEvaluations = jacobians;
  stats.linearSolves = newtonIterations;
  stats.lastStep_s = lastStep_s;
  stats.errorTestFailures = errorTestFails;
  stats.nonlinearSolveFailures = solveFails;
  stats.newtonConvergenceFailures = convergenceFails;
  return stats;
}

// Which component's weighted local error estimate |e_m| w_m is the largest after each accepted
// step (IntegratorSettings::recordErrorLeaders), in vectors of its own.
class ErrorLeaderCounter {
 public:
  ErrorLeaderCounter(N_Vector like, size_t n) : error_(N_VClone(like)), weights_(N_VClone(like)), steps_(n, 0) {
    if (!error_ || !weights_) throw std::runtime_error("CVODE BDF: N_VClone failed");
  }
  void count(void* memory) {
    if (CVodeGetEstLocalErrors(memory, error_.get()) < 0 || CVodeGetErrWeights(memory, weights_.get()) < 0) return;
    const double* e = N_VGetArrayPointer(error_.get());
    const double* w = N_VGetArrayPointer(weights_.get());
    size_t leader = 0;
    double largest = -1.0;
    for (size_t m = 0; m < steps_.size(); ++m) {
      const double weighted = std::abs(e[m] * w[m]);
      if (weighted > largest) largest = weighted, leader = m;
    }
    ++steps_[leader];
  }
  const std::vector<long>& steps() const { return steps_; }

 private:
  VectorHandle error_, weights_;
  std::vector<long> steps_;
};

// Copies CVODE's counters into the integrator's stats however integrate() is left.
class StatsRecorder {
 public:
  StatsRecorder(void* memory, const CallbackContext& context, IntegratorStats& stats,
                const std::optional<ErrorLeaderCounter>& leaders)
      : memory_(memory), context_(context), stats_(stats), leaders_(leaders) {}
  ~StatsRecorder() {
    stats_ = readStats(memory_);
    stats_.rhsEvaluations += context_.jacobianRhsCalls;  // our own Jacobian's, unseen by CVODE
    if (leaders_) stats_.errorLeaderSteps = leaders_->steps();
  }
  StatsRecorder(const StatsRecorder&) = delete;
  StatsRecorder& operator=(const StatsRecorder&) = delete;

 private:
  void* memory_;
  const CallbackContext& context_;
  IntegratorStats& stats_;
  const std::optional<ErrorLeaderCounter>& leaders_;
};

}  // namespace

CvodeBdf::CvodeBdf(OdeProblem problem, IntegratorSettings settings)
    : problem_(std::move(problem)), settings_(settings) {
  const std::string prefix = kPrefix;
  if (problem_.dimension <= 0) throw std::invalid_argument(prefix + "the problem dimension must be positive");
  if (!problem_.rhs) throw std::invalid_argument(prefix + "the problem has no right-hand side");
  if (!(settings_.rtol >= 0.0) || !(settings_.atol >= 0.0) || settings_.rtol + settings_.atol <= 0.0)
    throw std::invalid_argument(prefix + "rtol and atol must be >= 0 and not both 0");
  if (!(settings_.minStep_s >= 0.0) || !(settings_.maxStep_s >= 0.0) || !(settings_.initialStep_s >= 0.0))
    throw std::invalid_argument(prefix + "initialStep_s, minStep_s and maxStep_s must be >= 0");
  if (!settings_.adaptive)
    throw std::invalid_argument(prefix + "fixed-step mode (adaptive = false) is not available");
  if (settings_.maxSteps <= 0) throw std::invalid_argument(prefix + "maxSteps must be positive");
}

bool CvodeBdf::usesBandSolver() const { return problem_.lowerBandwidth >= 0 && problem_.upperBandwidth >= 0; }

double CvodeBdf::integrate(double t0_s, std::span<const double> y0, std::span<const double> outputTimes_s,
                           const StepCallback& onStep, const OutputCallback& onOutput) {
  const std::string prefix = kPrefix;
  const auto n = static_cast<size_t>(problem_.dimension);
  checkIntegrateArguments(prefix, problem_.dimension, t0_s, y0, outputTimes_s);
  stats_ = IntegratorStats{};
  if (outputTimes_s.empty()) return t0_s;
  const std::optional<size_t> firstPending = reportOutputsAtStart(t0_s, y0, outputTimes_s, onOutput);
  if (!firstPending || *firstPending == outputTimes_s.size()) return t0_s;
  size_t next = *firstPending;  // the first output not yet reported
  const double tEnd_s = outputTimes_s.back();

  CallbackContext context;
  context.rhs = &problem_.rhs;
  context.dimension = n;
  const ErrorMeasure errorMeasure(problem_.errorGroupOf, problem_.dimension, settings_.rtol, settings_.atol);
  context.errorMeasure = &errorMeasure;

  const auto length = static_cast<sunindextype>(n);
  SundialsContext sundials;
  VectorHandle y(N_VNew_Serial(length, sundials.get()));
  VectorHandle yOut(N_VNew_Serial(length, sundials.get()));
  if (!y || !yOut) throw std::runtime_error(prefix + "N_VNew_Serial failed");
  const RunningErrorMeasure runningMeasure(errorMeasure);
  installSerialVectorOperations(y.get());
  y->ops->nvwrmsnorm = groupedWrmsNorm;  // before CVodeInit, which clones y
  double* yData = N_VGetArrayPointer(y.get());
  double* yOutData = N_VGetArrayPointer(yOut.get());
  std::copy(y0.begin(), y0.end(), yData);

  MatrixHandle matrix;
  SolverHandle solver;
  const bool kinematic = usesBandSolver() && problem_.kinematicBlockSize > 0;
  if (kinematic) {
    if (problem_.kinematicJacobian) context.kinematicJacobian = &problem_.kinematicJacobian;
    const int blocks = static_cast<int>(n) / (2 * problem_.kinematicBlockSize);
    const bool reach = problem_.kinematicHeadReach;
    matrix.reset(makeKinematicSunMatrix(blocks, problem_.kinematicBlockSize, reach, sundials.get()));
    if (matrix) solver.reset(makeKinematicBlockSolver(blocks, problem_.kinematicBlockSize, reach, sundials.get()));
  } else if (usesBandSolver()) {
    // CVODE's difference-quotient band Jacobian needs only lower + upper + 1 RHS calls.
    const auto upper =
        static_cast<sunindextype>(std::min<size_t>(static_cast<size_t>(problem_.upperBandwidth), n - 1));
    const auto lower =
        static_cast<sunindextype>(std::min<size_t>(static_cast<size_t>(problem_.lowerBandwidth), n - 1));
    matrix.reset(SUNBandMatrix(length, upper, lower, sundials.get()));
    if (matrix) solver.reset(SUNLinSol_Band(y.get(), matrix.get(), sundials.get()));
  } else {
    matrix.reset(SUNDenseMatrix(length, length, sundials.get()));
    if (matrix) solver.reset(SUNLinSol_Dense(y.get(), matrix.get(), sundials.get()));
  }
  if (!matrix || !solver) throw std::runtime_error(prefix + "could not create the linear solver");

  CvodeHandle cvode(CVodeCreate(CV_BDF, sundials.get()));
  if (!cvode) throw std::runtime_error(prefix + "CVodeCreate failed");
  void* memory = cvode.get();
  std::optional<ErrorLeaderCounter> leaders;
  if (settings_.recordErrorLeaders) leaders.emplace(y.get(), n);
  StatsRecorder recorder(memory, context, stats_, leaders);
  checkSetup(CVodeSetErrHandlerFn(memory, cvodeErrorHandler, &context), "CVodeSetErrHandlerFn", context);
  checkSetup(CVodeInit(memory, cvodeRhs, t0_s, y.get()), "CVodeInit", context);
  checkSetup(CVodeSetUserData(memory, &context), "CVodeSetUserData", context);
  checkSetup(CVodeWFtolerances(memory, errorWeights), "CVodeWFtolerances", context);
  checkSetup(CVodeSetLinearSolver(memory, solver.get(), matrix.get()), "CVodeSetLinearSolver", context);
  if (kinematic) checkSetup(CVodeSetJacFn(memory, kinematicJacobian), "CVodeSetJacFn", context);
  checkSetup(CVodeSetMaxOrd(memory, kMaxOrder), "CVodeSetMaxOrd", context);
  checkSetup(CVodeSetStopTime(memory, tEnd_s), "CVodeSetStopTime", context);
  checkSetup(CVodeSetMinStep(memory, settings_.minStep_s), "CVodeSetMinStep", context);
  if (settings_.maxStep_s > 0.0)
    checkSetup(CVodeSetMaxStep(memory, settings_.maxStep_s), "CVodeSetMaxStep", context);
  if (settings_.initialStep_s > 0.0)
    checkSetup(CVodeSetInitStep(memory, settings_.initialStep_s), "CVodeSetInitStep", context);

  long steps = 0;
  long stepsNearFloor = 0;
  double t_s = t0_s;
  while (next < outputTimes_s.size()) {
    if (steps >= settings_.maxSteps)
      throw StepSizeError(prefix + "more than maxSteps = " + std::to_string(settings_.maxSteps) +
                              " steps needed; stopped at t = " + formatNumber(t_s) + " s",
                          t_s);
    double tReached_s = t_s;
    const int flag = CVode(memory, tEnd_s, y.get(), &tReached_s, CV_ONE_STEP);
    if (context.rhsError) std::rethrow_exception(context.rhsError);
    if (flag < 0) {
      sunrealtype tFailed_s = t_s, hLast_s = 0.0;
      CVodeGetCurrentTime(memory, &tFailed_s);
      CVodeGetCurrentStep(memory, &hLast_s);
      throw StepSizeError(prefix + flagName(flag) + " at t = " + formatNumber(tFailed_s) + " s (step " +
                              formatNumber(hLast_s) + " s)" +
                              (context.lastMessage.empty() ? "" : ": " + context.lastMessage),
                          tFailed_s);
    }
    ++steps;
    t_s = tReached_s;
    // Steps that succeed at the floor make no progress a user would wait for (an 80 m line
    // steps at 1e-2 to 1e-1 s): a run that stays there has collapsed as surely as one that
    // CVODE stops, and would otherwise crawl for hours.
    sunrealtype lastStep_s = 0.0;
    CVodeGetLastStep(memory, &lastStep_s);
    stepsNearFloor = lastStep_s < kCollapseFactor * settings_.minStep_s ? stepsNearFloor + 1 : 0;
    if (stepsNearFloor > kCollapseSteps)
      throw StepSizeError(prefix + "the step size collapsed: " + std::to_string(kCollapseSteps) +
                              " steps in a row shorter than " + formatNumber(kCollapseFactor) + " x min_step_s = " +
                              formatNumber(kCollapseFactor * settings_.minStep_s) + " s, at t = " + formatNumber(t_s) +
                              " s (step " + formatNumber(lastStep_s) + " s)",
                          t_s);
    if (leaders) leaders->count(memory);
    if (onStep) onStep(t_s, std::span<const double>(yData, n));

    while (next < outputTimes_s.size() && outputTimes_s[next] <= t_s) {
      const double tOut_s = outputTimes_s[next];
      const double* yAtOut = yData;
      if (tOut_s < t_s) {
        const int dkyFlag = CVodeGetDky(memory, tOut_s, 0, yOut.get());
        if (dkyFlag < 0)
          throw std::runtime_error(prefix + "CVodeGetDky at t = " + formatNumber(tOut_s) + " s failed with " +
                                   flagName(dkyFlag));
        yAtOut = yOutData;
      }
      if (onOutput && !onOutput(tOut_s, std::span<const double>(yAtOut, n))) return tOut_s;
      ++next;
    }
  }
  return tEnd_s;
}

}  // namespace buoysim
