#include "study/parallel_runs.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <numeric>
#include <exception>
#include <mutex>
#include <thread>

#include "study/interrupt.hpp"
#include "study/progress_bar.hpp"
#include "study/run_recorder.hpp"
#include "study/statics_gate.hpp"
#include "core/model/model.hpp"
#include "core/statics/statics.hpp"

namespace buoysim::study {

namespace {

RunOutcome executeRun(const RunJob& job, const std::function<bool()>& stopRequested) {
  RunOutcome outcome;
  const auto start = std::chrono::steady_clock::now();
  const SceneDef& scene = *job.scene;
  const Model model(scene.model);
  const StaticsResult statics = solveStatics(model);
  if (const auto refusal = staticsRefusal(model, statics)) {
    outcome.failure = *refusal;
    return outcome;
  }
  RunRecorder recorder(scene, job.scenePath, model, job.outputDir);
  std::shared_ptr<RunAnalysis> analysis;
  if (job.keepAnalysis)
    analysis =
        std::make_shared<RunAnalysis>(analysisWindowFor(scene.simulation, scene.model.waves), mooringSiteOf(model));
  const FrameSink sink = [&](const Frame& frame) {
    recorder.record(frame);
    if (analysis) analysis->add(frame);
    return !stopRequested();
  };
  const SimulationResult result = simulate(model, scene.simulation, statics.state, outputGrid(scene.simulation), sink);
  recorder.finish(statics, result);
  outcome.status = result.status;
  outcome.failure = result.failure;
  outcome.top_N = recorder.statistics().top_N;
  outcome.anchor_N = recorder.statistics().anchor_N;
  const TensionExtremes extremes = recorder.extremes();
  outcome.zeroUpcrossingPeriod_s = extremes.zeroUpcrossingPeriod_s;
  outcome.mostProbableMaximum_N = extremes.mostProbableMaximum_N;
  outcome.buoyDraft_m = recorder.statistics().buoyDraft_m;
  outcome.maxUtilisation = recorder.maxUtilisation();
  outcome.analysis = std::move(analysis);
  outcome.wallTime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

}  // namespace

double estimatedRunCost(const SceneDef& scene) {
  const double waveHeight_m = scene.model.waves.height_m;
  return scene.simulation.duration_s * std::pow(static_cast<double>(scene.model.line.elements), 1.4) *
         (1.0 + 0.5 * waveHeight_m * waveHeight_m);
}

std::vector<std::size_t> startOrder(const std::vector<RunJob>& jobs) {
  std::vector<double> cost(jobs.size());
  for (std::size_t j = 0; j < jobs.size(); ++j) cost[j] = estimatedRunCost(*jobs[j].scene);
  std::vector<std::size_t> order(jobs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cost[a] > cost[b]; });
  return order;
}

unsigned defaultThreadCount() {
  const unsigned cores = std::thread::hardware_concurrency();
  return cores == 0 ? 1 : cores;
}

std::vector<RunOutcome> runInParallel(const std::vector<RunJob>& jobs, unsigned threads,
                                      const std::string& progressLabel,
                                      const std::function<bool()>& stopRequested) {
  const std::function<bool()> stop = stopRequested ? stopRequested : std::function<bool()>(interruptRequested);
  std::vector<RunOutcome> outcomes(jobs.size());
  if (jobs.empty()) return outcomes;
  const unsigned workers = std::min<unsigned>(threads == 0 ? defaultThreadCount() : threads,
                                              static_cast<unsigned>(jobs.size()));
  const std::vector<std::size_t> order = startOrder(jobs);
  std::atomic<std::size_t> next{0};
  std::mutex progressMutex;
  std::size_t finished = 0;
  ProgressBar progress(progressLabel, static_cast<double>(jobs.size()), "runs/s");

  const auto work = [&] {
    for (std::size_t position = next.fetch_add(1); position < jobs.size(); position = next.fetch_add(1)) {
      const std::size_t index = order[position];
      RunOutcome& outcome = outcomes[index];
      if (stop()) {
        outcome.status = RunStatus::Interrupted;
        outcome.failure = "interrupted before it started";
      } else {
        // One bad run (a throwing statics or writer) must not take the sweep down with it.
        try {
          outcome = executeRun(jobs[index], stop);
        } catch (const std::exception& error) {
          outcome.status = RunStatus::Failed;
          outcome.failure = error.what();
        }
      }
      const std::lock_guard lock(progressMutex);
      progress.update(static_cast<double>(++finished));
    }
  };
  std::vector<std::thread> pool;
  for (unsigned w = 1; w < workers; ++w) pool.emplace_back(work);
  work();  // the calling thread is one of the workers
  for (std::thread& thread : pool) thread.join();
  progress.finish();
  return outcomes;
}

}  // namespace buoysim::study
