#include "cli/StopOnSignals.hpp"

#include <csignal>
#include <cstdlib>

#include "runtime/StopClock.hpp"

namespace cdpr {

namespace {

volatile std::sig_atomic_t received = 0;
struct sigaction previousInterrupt, previousTerminate;

extern "C" void askStop(int signal) {
  if (received == signal) {  // the second one: no more waiting
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  received = signal;
  stopAsked.store(true, std::memory_order_relaxed);
}

}  // namespace

StopOnSignals::StopOnSignals() {
  struct sigaction action {};
  action.sa_handler = askStop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previousInterrupt);
  sigaction(SIGTERM, &action, &previousTerminate);
}

StopOnSignals::~StopOnSignals() {
  sigaction(SIGINT, &previousInterrupt, nullptr);
  sigaction(SIGTERM, &previousTerminate, nullptr);
}

void StopOnSignals::endAsSignalled() const {
  const int signal = received;
  std::signal(signal, SIG_DFL);
  std::raise(signal);
  std::_Exit(128 + signal);  // a signal whose default action does not end the process
}

}  // namespace cdpr
