#include "study/parallel_runs.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <numeric>
#include <exception>
#include <mutex>
#include <thread>

#include "study/recorded_run.hpp"
#include "study/run_figures.hpp"
#include "study/run_start.hpp"

namespace buoysim::study {

namespace {

RunOutcome executeRun(const RunJob& job, const RunControl& control) {
  RunOutcome outcome;
  const auto start = std::chrono::steady_clock::now();
  const RunStart runStart(*job.scene);
  std::shared_ptr<RunAnalysis> analysis;
  std::vector<FrameConsumer> consumers;
  if (job.keepAnalysis) {
    analysis = std::make_shared<RunAnalysis>(runAnalysisFor(*job.scene, runStart.model));
    consumers.push_back(onOutputGrid(*job.scene, [&analysis](const Frame& frame) { return (*analysis)(frame); }));
  }
  if (job.frameSink) consumers.push_back(onOutputGrid(*job.scene, job.frameSink(runStart.model)));
  // Each run's own progress would garble the pool's; the pool counts runs.
  const RunControl runControl{control.stopAfterStep, control.stopRequested, nullptr};
  const RecordedRun run = recordRun(runStart, job.scenePath, job.outputDir, consumers, runControl);
  outcome.status = run.result.status;
  outcome.failure = run.result.failure;
  outcome.top_N = run.top_N;
  outcome.anchor_N = run.anchor_N;
  outcome.zeroUpcrossingPeriod_s = run.extremes.zeroUpcrossingPeriod_s;
  outcome.mostProbableMaximum_N = run.extremes.mostProbableMaximum_N;
  outcome.buoyDraft_m = run.buoyDraft_m;
  outcome.maxUtilisation = run.maxUtilisation;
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

std::vector<RunOutcome> runInParallel(const std::vector<RunJob>& jobs, unsigned threads, const RunControl& control,
                                      const std::string& progressLabel) {
  std::vector<RunOutcome> outcomes(jobs.size());
  if (jobs.empty()) return outcomes;
  const unsigned workers = std::min<unsigned>(threads == 0 ? defaultThreadCount() : threads,
                                              static_cast<unsigned>(jobs.size()));
  const std::vector<std::size_t> order = startOrder(jobs);
  std::atomic<std::size_t> next{0};
  std::mutex progressMutex;
  std::size_t finished = 0;
  ProgressReport progress(control.progress, progressLabel, static_cast<double>(jobs.size()), "runs/s");

  const auto work = [&] {
    for (std::size_t position = next.fetch_add(1); position < jobs.size(); position = next.fetch_add(1)) {
      const std::size_t index = order[position];
      RunOutcome& outcome = outcomes[index];
      if (control.stopAsked()) {
        outcome.status = RunStatus::Interrupted;
        outcome.failure = "interrupted before it started";
      } else {
        // One bad run (a refused statics, a throwing writer) must not take the others down.
        try {
          outcome = executeRun(jobs[index], control);
        } catch (const std::exception& error) {
          outcome.status = RunStatus::Failed;
          outcome.failure = error.what();
        }
        if (jobs[index].finished) {
          try {
            jobs[index].finished(outcome);
          } catch (const std::exception& error) {
            outcome.status = RunStatus::Failed;
            outcome.failure = error.what();
          }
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
