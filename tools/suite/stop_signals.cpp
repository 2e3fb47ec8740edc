#include "tools/suite/stop_signals.h"

#include <pthread.h>
#include <signal.h>

#include <cerrno>
#include <ctime>

namespace invd {
namespace {

sigset_t stopSet() {
  sigset_t s;
  sigemptyset(&s);
  sigaddset(&s, SIGINT);
  sigaddset(&s, SIGTERM);
  return s;
}

}  // namespace

void blockStopSignals() {
  const sigset_t s = stopSet();
  pthread_sigmask(SIG_BLOCK, &s, nullptr);
}

void unblockStopSignals() {
  const sigset_t s = stopSet();
  pthread_sigmask(SIG_UNBLOCK, &s, nullptr);
}

int takeStopSignal(int wait_ms) {
  const sigset_t s = stopSet();
  timespec t{wait_ms / 1000, long(wait_ms % 1000) * 1000000L};
  for (;;) {
    const int sig = sigtimedwait(&s, nullptr, &t);
    if (sig > 0) return sig;
    if (errno != EINTR) return 0;  // EAGAIN: none within wait_ms
  }
}

StopSignalScope::StopSignalScope() {
  sigset_t old;
  const sigset_t s = stopSet();
  pthread_sigmask(SIG_BLOCK, &s, &old);
  was_blocked_[0] = sigismember(&old, SIGINT) == 1;
  was_blocked_[1] = sigismember(&old, SIGTERM) == 1;
}

StopSignalScope::~StopSignalScope() {
  sigset_t s;
  sigemptyset(&s);
  if (!was_blocked_[0]) sigaddset(&s, SIGINT);
  if (!was_blocked_[1]) sigaddset(&s, SIGTERM);
  pthread_sigmask(SIG_UNBLOCK, &s, nullptr);
}

}  // namespace invd
