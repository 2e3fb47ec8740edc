// SIGINT and SIGTERM for the commands that run children or train for long: blocked and taken
// synchronously (sigtimedwait) instead of by a handler, so that the command stops its children,
// keeps what finished and exits 128 + signal, with no global flag.
#pragma once

namespace invd {

// Blocks SIGINT and SIGTERM in the calling thread (and the threads it starts later). Call it in
// main before any thread starts, for commands that take their stop signals.
void blockStopSignals();

// Unblocks them: in a forked child before exec (the mask is inherited across exec).
void unblockStopSignals();

// A pending SIGINT or SIGTERM, consumed, waiting at most wait_ms for one; 0 when none. Only
// sees signals that are blocked (blockStopSignals or StopSignalScope).
int takeStopSignal(int wait_ms = 0);

// 128 + signal: the exit code of a command stopped by it (130 for SIGINT, 143 for SIGTERM).
inline int stoppedExitCode(int signal) { return 128 + signal; }

// Blocks SIGINT and SIGTERM for its lifetime and restores the mask before (a library call that
// takes them, when its caller did not block them: the Python module).
class StopSignalScope {
 public:
  StopSignalScope();
  ~StopSignalScope();
  StopSignalScope(const StopSignalScope&) = delete;
  StopSignalScope& operator=(const StopSignalScope&) = delete;

 private:
  bool was_blocked_[2];
};

}  // namespace invd
