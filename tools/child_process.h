// Runs the invdrive binary (or any program) as a child process with its output in a log file,
// for the commands that orchestrate other commands (ablate, compare).
#pragma once

#include <string>
#include <vector>

namespace invd {

// Runs `program args...` in its own process group, appending its stdout and stderr to `log`
// (its folder is created); waits. Returns the exit code, or 128 + signal when it was killed, or
// 127 when it could not start. A stop signal taken meanwhile (stop_signals.h; the caller blocked
// them) is passed on to the child, which gets kStopGraceSeconds to stop cleanly (a training
// writes its checkpoint, a suite its reports) before SIGKILL; `stopped_by` then holds it.
int runChild(const std::string& program, const std::vector<std::string>& args,
             const std::string& log, int* stopped_by = nullptr);

constexpr double kChildStopGraceSeconds = 60;

}  // namespace invd
