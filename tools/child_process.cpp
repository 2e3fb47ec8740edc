#include "tools/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "tools/suite/stop_signals.h"

namespace invd {

int runChild(const std::string& program, const std::vector<std::string>& args,
             const std::string& log, int* stopped_by) {
  const std::filesystem::path parent = std::filesystem::path(log).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  std::vector<std::string> all{program};
  all.insert(all.end(), args.begin(), args.end());
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    setpgid(0, 0);
    unblockStopSignals();
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  setpgid(pid, pid);
  int status = 0, stop = 0;
  std::chrono::steady_clock::time_point asked;
  for (;;) {
    const pid_t got = waitpid(pid, &status, WNOHANG);
    if (got == pid) break;
    if (got < 0 && errno != EINTR) return 127;
    if (!stop && (stop = takeStopSignal(50))) {
      if (kill(-pid, stop) != 0) kill(pid, stop);
      asked = std::chrono::steady_clock::now();
    } else if (stop) {
      const double waited =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - asked).count();
      if (waited > kChildStopGraceSeconds && kill(-pid, SIGKILL) != 0) kill(pid, SIGKILL);
      usleep(50000);
    }
  }
  if (stopped_by) *stopped_by = stop;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 127;
}

}  // namespace invd
