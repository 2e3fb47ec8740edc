// Runs the invdrive binary (or any program) as a child process with its output in a log file,
// for the commands that orchestrate other commands (ablate, compare).
#pragma once

#include <string>
#include <vector>

namespace invd {

// Runs `program args...`, appending its stdout and stderr to `log` (its folder is created);
// waits. Returns the exit code, or 128 + signal when it was killed, or 127 when it could not
// start.
int runChild(const std::string& program, const std::vector<std::string>& args,
             const std::string& log);

}  // namespace invd
