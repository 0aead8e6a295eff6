#include "campaign/runner.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "common/atomic_file.hpp"
#include "common/input_error.hpp"
#include "common/parent_watch.hpp"
#include "dem/io/checkpoint.hpp"
#include "dem/io/scene_toml.hpp"

extern char** environ;

namespace hscell::campaign {
namespace {

std::string read_text(const fs::path& p, bool& ok) {
  std::ifstream in(p, std::ios::binary);
  ok = static_cast<bool>(in);
  if (!ok) return {};
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

const char* state_name(CaseState s) {
  switch (s) {
    case CaseState::done: return "done";
    case CaseState::missing: return "missing";
    case CaseState::partial: return "partial";
    case CaseState::stale: return "stale";
  }
  return "?";
}

namespace {

// scene.toml of the folder is the scene the campaign asks for. Compared as scenes, not as text:
// a folder written before a key existed lacks its line, and is still the same run when the new
// key's default is what the campaign asks for now.
bool same_scene(const fs::path& dir, const std::string& scene_text) {
  bool ok = false;
  const std::string scene = read_text(dir / "scene.toml", ok);
  if (!ok) return false;
  if (scene == scene_text) return true;
  try {
    const std::string as_read = dem::scene_to_toml(dem::load_scene_text(scene, (dir / "scene.toml").string()));
    const std::string wanted = dem::scene_to_toml(dem::load_scene_text(scene_text, "campaign"));
    return as_read == wanted;
  } catch (const InputError&) {
    return false;  // a key this hscell no longer knows, or a damaged file
  }
}

}  // namespace

CaseState case_state(const fs::path& dir, const std::string& scene_text) {
  bool ok = false;
  std::string summary = read_text(dir / "summary.json", ok);
  if (!ok) return fs::exists(dir / "scene.toml") ? CaseState::partial : CaseState::missing;
  nlohmann::json j = nlohmann::json::parse(summary, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.value("complete", false)) return CaseState::partial;
  if (!fs::exists(dir / "scene.toml")) return CaseState::partial;
  return same_scene(dir, scene_text) ? CaseState::done : CaseState::stale;
}

bool resumes_from_checkpoint(const CaseJob& job) {
  return case_state(job.dir, job.scene_text) == CaseState::partial && fs::exists(job.dir / dem::kCheckpointFile) &&
         same_scene(job.dir, job.scene_text);
}

void prepare_case(const CaseJob& job) {
  fs::create_directories(job.dir);
  if (resumes_from_checkpoint(job)) return;  // its outputs so far are what it continues
  for (const char* f : {"summary.json", "batches.csv", "scene.toml", "profile.csv"}) {
    std::error_code ec;
    fs::remove(job.dir / f, ec);
  }
  write_file_atomic(job.dir / "input.toml", job.scene_text);
}

CaseCommand hscell_run_command(const fs::path& hscell_exe) {
  return [hscell_exe](const CaseJob& job, int threads) {
    const std::string t = std::to_string(std::max(1, threads));
    // Not --quiet: a case's log.txt (not a terminal) gets its run's line per batch, so that a
    // case of an hour can be followed (`tail -f`) while the campaign's own display counts cases.
    if (resumes_from_checkpoint(job))
      return std::vector<std::string>{hscell_exe.string(), "run", "--resume", job.dir.string(), "--or-restart",
                                      "--threads", t};
    // --overwrite: the campaign has judged the folder (case_state) and clears what it reruns.
    return std::vector<std::string>{hscell_exe.string(), "run", (job.dir / "input.toml").string(), "--out",
                                    job.dir.string(), "--overwrite", "--threads", t};
  };
}

pid_t spawn(const std::vector<std::string>& argv, const fs::path& log) {
  if (argv.empty()) throw std::runtime_error("spawn: empty command");
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  // A child run ends with the campaign (common/parent_watch.hpp).
  std::vector<std::string> env = environment_for_child();
  std::vector<char*> envp;
  for (auto& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = 0;
  int rc = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
  return pid;
}

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

int wait_child(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return 1;
  }
  return exit_code_of(status);
}

int run_case_blocking(const CaseJob& job, int threads, const CaseCommand& command) {
  prepare_case(job);
  pid_t pid = spawn(command(job, threads), job.dir / "log.txt");
  int code = wait_child(pid);
  if (code == 0 && case_state(job.dir, job.scene_text) != CaseState::done) code = 1;
  return code;
}

RunReport run_local(const std::vector<CaseJob>& jobs, const LocalOptions& opts, const CaseCommand& command,
                    const CaseFinished& on_finished, std::atomic<bool>& stop) {
  RunReport report;
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  bool forwarded = false;
  const int slots = std::max(1, opts.jobs);
  while (next < jobs.size() || !running.empty()) {
    if (stop && !forwarded) {
      for (const auto& [pid, _] : running) ::kill(pid, SIGINT);
      forwarded = true;
    }
    while (!stop && next < jobs.size() && static_cast<int>(running.size()) < slots) {
      const CaseJob& job = jobs[next];
      try {
        prepare_case(job);
        running[spawn(command(job, opts.threads), job.dir / "log.txt")] = next;
        if (on_finished) on_finished(next, -1, false);  // -1: started
      } catch (const std::exception& e) {
        std::ofstream(job.dir / "log.txt", std::ios::app) << "campaign: " << e.what() << "\n";
        report.failed.push_back(next);
        if (on_finished) on_finished(next, 127, false);
      }
      ++next;
    }
    if (running.empty()) break;  // stopped with nothing left running
    // Polled, so that a stop (Ctrl-C, or a `kill` of the campaign alone) reaches the running
    // cases at once, not when one of them has finished by itself.
    int status = 0;
    pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      continue;
    }
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    const std::size_t j = it->second;
    running.erase(it);
    int code = exit_code_of(status);
    const bool done = case_state(jobs[j].dir, jobs[j].scene_text) == CaseState::done;
    if (code == 0 && !done) code = 1;
    (done ? report.ran : report.failed).push_back(j);
    if (on_finished) on_finished(j, code, done);
  }
  report.interrupted = stop.load();
  return report;
}

CampaignProgress::CampaignProgress(Progress::Mode mode, std::size_t total, std::size_t already_done)
    : progress_(mode), total_(total), already_(already_done) {}

std::string CampaignProgress::status() const {
  std::ostringstream o;
  o << "cases " << (already_ + done_) << "/" << total_ << " done, " << running_ << " running";
  if (failed_) o << ", " << failed_ << " failed";
  return o.str();
}

void CampaignProgress::started(const CaseJob& job) {
  ++running_;
  const std::size_t todo = total_ - already_;
  progress_.milestone(todo ? static_cast<double>(done_ + failed_) / todo : 1.0,
                      status() + "; " + job.spec.folder + " started, its progress in " + (job.dir / "log.txt").string());
}

void CampaignProgress::finished(const CaseJob& job, int exit_code, bool done, double seconds) {
  if (running_) --running_;
  (done ? done_ : failed_)++;
  const std::size_t todo = total_ - already_;
  std::ostringstream o;
  o << status() << "; " << job.spec.folder << (done ? " done" : " FAILED (exit " + std::to_string(exit_code) + ")");
  if (seconds > 0) o << " in " << static_cast<int>(seconds + 0.5) << " s";
  progress_.milestone(todo ? static_cast<double>(done_ + failed_) / todo : 1.0, o.str());
}

}  // namespace hscell::campaign
