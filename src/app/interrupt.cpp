#include "app/interrupt.hpp"

#include <atomic>
#include <charconv>
#include <csignal>
#include <cstdlib>
#include <fmt/format.h>
#include <string_view>

#include "study/usage_error.hpp"

namespace buoysim::app {

namespace {

std::atomic<int> receivedSignal{0};
static_assert(std::atomic<int>::is_always_lock_free);

// The test hook's frame count (0 = off) and signal, and the polls so far (sweeps poll
// from several threads).
std::atomic<long> raiseAfterPolls{0};
std::atomic<int> signalToRaise{SIGINT};
std::atomic<long> polls{0};

extern "C" void onSignal(int signal) { receivedSignal.store(signal); }

void readTestHook() {
  const char* after = std::getenv("BUOYSIM_TEST_RAISE_SIGNAL_AFTER_FRAMES");
  if (after == nullptr) return;
  const std::string_view text(after);
  long frames = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), frames);
  if (error != std::errc() || end != text.data() + text.size() || frames < 1)
    throw study::UsageError(
        fmt::format("BUOYSIM_TEST_RAISE_SIGNAL_AFTER_FRAMES: expected a whole number >= 1, found '{}'", text));
  const char* name = std::getenv("BUOYSIM_TEST_RAISE_SIGNAL");
  const std::string_view signalName = name == nullptr ? "INT" : name;
  if (signalName != "INT" && signalName != "TERM")
    throw study::UsageError(
        fmt::format("BUOYSIM_TEST_RAISE_SIGNAL: expected INT or TERM, found '{}'", signalName));
  signalToRaise.store(signalName == "INT" ? SIGINT : SIGTERM);
  raiseAfterPolls.store(frames);
}

}  // namespace

void installInterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = onSignal;
  action.sa_flags = SA_RESETHAND;  // the second signal takes the default action: terminate
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  readTestHook();
}

bool interruptRequested() { return receivedSignal.load() != 0; }

bool pollInterrupt() {
  const long hookAt = raiseAfterPolls.load();
  if (hookAt > 0 && polls.fetch_add(1) + 1 == hookAt) std::raise(signalToRaise.load());
  return interruptRequested();
}

int interruptExitCode() {
  const int signal = receivedSignal.load();
  return signal == 0 ? 0 : 128 + signal;
}

study::RunControl signalRunControl(study::ProgressSink* progress) {
  return {pollInterrupt, interruptRequested, progress};
}

}  // namespace buoysim::app
