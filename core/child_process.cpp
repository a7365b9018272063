#include "child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <iostream>

namespace folar {

namespace {

// Waits for pid for up to seconds; true once it has ended (and been reaped).
bool reapWithin(pid_t pid, double seconds, int& status) {
  for (int i = 0; i < int(seconds * 100); ++i) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return true;
    const timespec tick{0, 10'000'000};
    ::nanosleep(&tick, nullptr);
  }
  return false;
}

}  // namespace

int runChild(const std::vector<std::string>& argv, bool quiet) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int nullFd = quiet ? ::open("/dev/null", O_WRONLY | O_CLOEXEC) : -1;
  std::cout.flush();
  std::fflush(stdout);
  // SIGINT and SIGTERM (and the child's SIGCHLD) are taken by sigtimedwait below, not by handlers.
  sigset_t watched, previous;
  sigemptyset(&watched);
  sigaddset(&watched, SIGINT);
  sigaddset(&watched, SIGTERM);
  sigaddset(&watched, SIGCHLD);
  pthread_sigmask(SIG_BLOCK, &watched, &previous);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    // Only async-signal-safe calls until exec.
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the parent died before the line above
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    ::sigprocmask(SIG_SETMASK, &previous, nullptr);
    if (nullFd >= 0) ::dup2(nullFd, 1);
    ::dup2(1, 2);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  if (nullFd >= 0) ::close(nullFd);
  if (pid < 0) {
    pthread_sigmask(SIG_SETMASK, &previous, nullptr);
    return 127;
  }
  int status = 0;
  for (;;) {
    if (::waitpid(pid, &status, WNOHANG) == pid) break;
    const timespec timeout{0, 200'000'000};
    siginfo_t info;
    const int sig = ::sigtimedwait(&watched, &info, &timeout);
    if (sig != SIGINT && sig != SIGTERM) continue;
    // Interrupted: stop the child (its group), then end as the signal would have ended us.
    ::kill(-pid, SIGTERM);
    if (!reapWithin(pid, 2.0, status)) {
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &status, 0);
    }
    std::cout.flush();
    std::fflush(stdout);
    std::fprintf(stderr, "folar: interrupted (%s); stopped %s\n", sig == SIGINT ? "SIGINT" : "SIGTERM",
                 args[0]);
    ::signal(sig, SIG_DFL);
    sigset_t only;
    sigemptyset(&only);
    sigaddset(&only, sig);
    ::raise(sig);
    pthread_sigmask(SIG_UNBLOCK, &only, nullptr);  // delivered here: the process ends
    ::_exit(128 + sig);
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 127;
}

}  // namespace folar
