#pragma once
// Running cases: each one a child process in its own folder, so a crash of one case cannot take
// the campaign down; locally with up to --jobs children at once, or over MPI ranks.
#include <sys/types.h>

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "campaign/campaign.hpp"
#include "common/progress.hpp"

namespace hscell::campaign {

// A case with where it runs and the scene it runs.
struct CaseJob {
  CaseSpec spec;
  fs::path dir;
  std::string scene_text;
};

enum class CaseState { done, missing, partial, stale };
const char* state_name(CaseState s);

// done: summary.json says "complete": true and scene.toml equals `scene_text`; stale: complete
// but for another scene; partial: started, interrupted or crashed (or unreadable); missing.
CaseState case_state(const fs::path& dir, const std::string& scene_text);

// An interrupted case (Ctrl-C, a crash, a cluster's time limit) of the scene asked for, with a
// checkpoint: it continues from there instead of starting again.
bool resumes_from_checkpoint(const CaseJob& job);

// Writes dir/input.toml (the scene to run) and removes the outputs of an earlier attempt,
// unless the case resumes from its checkpoint.
void prepare_case(const CaseJob& job);

// The program a case runs: argv[0] is the executable. `threads` is the OpenMP threads to ask for.
using CaseCommand = std::function<std::vector<std::string>(const CaseJob& job, int threads)>;
// `hscell run DIR/input.toml --out DIR --quiet --threads T`, or `hscell run --resume DIR ...`
// for a case that resumes from its checkpoint.
CaseCommand hscell_run_command(const fs::path& hscell_exe);

// Starts argv with stdout and stderr appended to `log`; returns the child's pid (throws on failure).
pid_t spawn(const std::vector<std::string>& argv, const fs::path& log);
// Waits for the child; its exit code, 128 + signal when killed.
int wait_child(pid_t pid);
// The exit code of a child that waitpid reported ended (`status` as waitpid wrote it).
int exit_code_of(int status);

// What happened to the cases a run was given.
struct RunReport {
  std::vector<std::size_t> ran;     // indices (into the jobs given) that finished complete
  std::vector<std::size_t> failed;  // exited non-zero or left no complete summary
  bool interrupted = false;
};

// Called when a case starts (exit_code -1) and when it finishes: index into jobs, its exit
// code, whether it is done now.
using CaseFinished = std::function<void(std::size_t job, int exit_code, bool done)>;

struct LocalOptions {
  int jobs = 1;
  int threads = 1;  // per case
};

// Runs the jobs, up to `jobs` at a time; stops starting new ones when `stop` turns true and
// passes SIGINT on to the running children (which save what they have and exit 130).
RunReport run_local(const std::vector<CaseJob>& jobs, const LocalOptions& opts, const CaseCommand& command,
                    const CaseFinished& on_finished, std::atomic<bool>& stop);

// Runs one case to the end (prepare, spawn, wait, check): its exit code, 1 when it exited 0
// without a complete summary.
int run_case_blocking(const CaseJob& job, int threads, const CaseCommand& command);

// Campaign-level display: cases done (of those to run now), running, failed, ETA.
class CampaignProgress {
 public:
  CampaignProgress(Progress::Mode mode, std::size_t total, std::size_t already_done);
  void started(const CaseJob& job);
  void finished(const CaseJob& job, int exit_code, bool done, double seconds);
  std::size_t failed() const { return failed_; }

 private:
  std::string status() const;
  Progress progress_;
  std::size_t total_, already_, done_ = 0, failed_ = 0, running_ = 0;
};

}  // namespace hscell::campaign
