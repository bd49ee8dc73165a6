#include "interrupt.hpp"

#include <atomic>
#include <csignal>

namespace buoysim::app {

namespace {
std::atomic<int> receivedSignal{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void onSignal(int signal) { receivedSignal.store(signal); }
}  // namespace

void installInterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool interruptRequested() { return receivedSignal.load() != 0; }

int interruptExitCode() {
  const int signal = receivedSignal.load();
  return signal == 0 ? 0 : 128 + signal;
}

}  // namespace buoysim::app
