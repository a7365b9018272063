// What the reliability and crash tests need to run build/folar as a user (or a killer) would:
// small scene files, processes started with an environment and a log file, waited for, stopped
// and signalled, and files read whole.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "test_util.h"

namespace folar::test {

// The binaries under test (FOLAR_EXE_UNDER_TEST, FOLAR_GL_EXE_UNDER_TEST override the build's:
// to run these tests against another build, such as one from before a fix).
inline std::string folarExe() {
  const char* e = std::getenv("FOLAR_EXE_UNDER_TEST");
  return e && *e ? e : FOLAR_EXE;
}

#ifdef FOLAR_GL_EXE
inline std::string folarGlExe() {
  const char* e = std::getenv("FOLAR_GL_EXE_UNDER_TEST");
  return e && *e ? e : FOLAR_GL_EXE;
}
#endif

inline std::string readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void writeBytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// A scene of the thesis's Group 1 view: size x size pixels at density sigma, with its tables'
// resolutions given (raymap, LSM, ILSM); the camera moved along its axis by shift.
inline std::string groupOneScene(int size, double sigma, int raymap = 16, int lsm = 12, int ilsm = 12,
                                 const std::string& extra = "") {
  std::ostringstream s;
  s << R"({"camera": {"position": [0, 1.472, 0.910], "direction": [0, -0.851, -0.526],
  "up": [0, -0.526, -0.851], "width": )"
    << size << ", \"height\": " << size << R"(}, "fog": {"sigma": )" << sigma << R"(},
  "laser": {"origin": [-0.310, -0.252, 0], "direction": [0, 0, 1]},
  "particles": [{"center": [0, 0, 0], "size": 2.0}],
  "tables": {"raymap_res": )"
    << raymap << ", \"lsm_res\": " << lsm << ", \"ilsm_res\": " << ilsm << "}" << extra << "}\n";
  return s.str();
}

// A shell command line of folar with these arguments (each quoted).
inline std::string folarCommand(const std::vector<std::string>& args) {
  std::string cmd = "'" + folarExe() + "'";
  for (const std::string& a : args) {
    std::string quoted;
    for (char c : a) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    cmd += " '" + quoted + "'";
  }
  return cmd;
}

inline CommandResult runFolar(const std::vector<std::string>& args, const std::string& environment = "") {
  return runCommand((environment.empty() ? "" : "env " + environment + " ") + folarCommand(args));
}

// A child process: program with args, extra environment entries ("NAME=value"), standard output
// and error into logFile.
inline pid_t spawn(const std::string& program, const std::vector<std::string>& args,
                   const std::vector<std::string>& environment, const std::string& logFile) {
  std::vector<std::string> argv = {program};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargs;
  for (std::string& a : argv) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  std::vector<std::string> env = environment;
  const pid_t pid = ::fork();
  if (pid == 0) {
    for (std::string& e : env) ::putenv(e.data());
    const int fd = ::open(logFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::execv(cargs[0], cargs.data());
    ::_exit(127);
  }
  if (pid < 0) throw std::runtime_error("fork failed");
  return pid;
}

// How a waited-for process ended.
struct Ended {
  bool exited = false, signalled = false, stopped = false, timedOut = false;
  int code = 0;  // exit code or signal
};

// Waits up to seconds for pid to end (or, with stops, to stop).
inline Ended waitFor(pid_t pid, double seconds, bool stops = false) {
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    int status = 0;
    const pid_t r = ::waitpid(pid, &status, WNOHANG | (stops ? WUNTRACED : 0));
    if (r == pid) {
      if (WIFEXITED(status)) return {true, false, false, false, WEXITSTATUS(status)};
      if (WIFSIGNALED(status)) return {false, true, false, false, WTERMSIG(status)};
      if (WIFSTOPPED(status)) return {false, false, true, false, WSTOPSIG(status)};
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > seconds)
      return {false, false, false, true, 0};
    const timespec tick{0, 5'000'000};
    ::nanosleep(&tick, nullptr);
  }
}

// Waits up to seconds for a file to exist.
inline bool waitForFile(const std::filesystem::path& path, double seconds) {
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < seconds) {
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) return true;
    const timespec tick{0, 10'000'000};
    ::nanosleep(&tick, nullptr);
  }
  return false;
}

// The files of a folder (recursively), by path relative to it, with their bytes.
inline std::vector<std::pair<std::string, std::string>> folderContents(const std::filesystem::path& dir) {
  std::vector<std::pair<std::string, std::string>> out;
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
    if (it->is_regular_file())
      out.emplace_back(std::filesystem::relative(it->path(), dir).string(), readBytes(it->path()));
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace folar::test
