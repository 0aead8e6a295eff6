#pragma once
// Runs the hscell binary in a shell and captures what it prints and its exit code.
#include <sys/wait.h>
#include <unistd.h>

#include <signal.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

namespace hscell::testing {

struct CommandResult {
  int exit_code;
  std::string output;  // stdout and stderr together
};

inline CommandResult run_hscell(const std::string& args) {
  std::string cmd = std::string("'") + HSCELL_BINARY + "' " + args + " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

inline std::filesystem::path fresh_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("hscell_cli_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d;
}

// Starts hscell in the background and returns its pid.
inline pid_t start_hscell(const std::string& args) {
  pid_t pid = ::fork();
  if (pid == 0) {
    std::string cmd = std::string("exec '") + HSCELL_BINARY + "' " + args + " > /dev/null 2>&1";
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

inline int signal_and_wait(pid_t pid, int sig) {
  ::kill(pid, sig);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

// Starts hscell in the background, sends it `sig` after `seconds` and returns its wait status.
inline int run_and_signal(const std::string& args, double seconds, int sig) {
  const pid_t pid = start_hscell(args);
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  return signal_and_wait(pid, sig);
}

// The same, the signal sent as soon as `file` exists (a run's first checkpoint, say): the
// moment does not depend on how fast the binary starts (under the sanitizers, slowly).
inline int run_and_signal_once(const std::string& args, const std::filesystem::path& file, int sig) {
  const pid_t pid = start_hscell(args);
  for (int i = 0; i < 60000 && !std::filesystem::exists(file); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return signal_and_wait(pid, sig);
}

}  // namespace hscell::testing
