// SIGINT and SIGTERM (a Ctrl-C, a batch scheduler's notice) turned into a stop request for the
// commands that write files as they go: the running computation ends at its next clock check,
// what is finished stays written, and the process then ends by the same signal, so that a shell
// or a scheduler sees an interrupted run. A second signal ends the process at once.
#pragma once

namespace cdpr {

class StopOnSignals {
 public:
  StopOnSignals();   // installs the handlers
  ~StopOnSignals();  // puts the previous ones back
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

  // Once the files are valid: ends the process by the signal that asked the stop.
  [[noreturn]] void endAsSignalled() const;
};

}  // namespace cdpr
