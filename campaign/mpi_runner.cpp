#include "campaign/mpi_runner.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <fstream>
#include <stdexcept>
#include <thread>

#ifdef HSCELL_HAVE_MPI
#include <mpi.h>
#endif

#include "common/input_error.hpp"

namespace hscell::campaign {

#ifdef HSCELL_HAVE_MPI

MpiSession::MpiSession() {
  int inited = 0;
  MPI_Initialized(&inited);
  if (!inited) MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
}

void MpiSession::barrier() const { MPI_Barrier(MPI_COMM_WORLD); }

int MpiSession::broadcast(int value) const {
  MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return value;
}

namespace {
constexpr int kTagReady = 1;  // worker -> master: {finished case or -1, its exit code}
constexpr int kTagTask = 2;   // master -> worker: case index, or -1 for stop

// A rank other than 0: each request for a case carries the one it finished (-1 at first).
RunReport serve_as_worker(const MpiSession& mpi, const std::vector<CaseJob>& jobs, int threads,
                          const CaseCommand& command, std::atomic<bool>& stop) {
  RunReport report;
  int msg[2] = {-1, 0};
  for (;;) {
    MPI_Send(msg, 2, MPI_INT, 0, kTagReady, MPI_COMM_WORLD);
    int task = -1;
    MPI_Recv(&task, 1, MPI_INT, 0, kTagTask, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (task < 0) break;
    const std::size_t j = static_cast<std::size_t>(task);
    int code = 1;
    try {
      code = run_case_blocking(jobs[j], threads, command);
    } catch (const std::exception& e) {
      std::ofstream(jobs[j].dir / "log.txt", std::ios::app) << "campaign (rank " << mpi.rank() << "): " << e.what() << "\n";
    }
    (code == 0 ? report.ran : report.failed).push_back(j);
    msg[0] = task;
    msg[1] = code;
  }
  report.interrupted = stop.load();
  return report;
}

// Rank 0: the queue, the workers, and a case of its own at a time.
class Dispatcher {
 public:
  Dispatcher(const MpiSession& mpi, const std::vector<CaseJob>& jobs, const std::vector<std::size_t>& todo, int threads,
             const CaseCommand& command, const CaseFinished& on_finished, std::atomic<bool>& stop)
      : jobs_(jobs), todo_(todo), threads_(threads), command_(command), on_finished_(on_finished),
        stop_(stop), workers_left_(mpi.size() - 1) {}

  RunReport run() {
    while (workers_left_ > 0 || own_ > 0 || (!stop_ && next_ < todo_.size())) {
      if (stop_ && own_ > 0 && !forwarded_) {
        ::kill(own_, SIGINT);
        forwarded_ = true;
      }
      // Each stage in turn, every round: rank 0 sleeps only when none of them had anything to do.
      const bool started = own_ < 0 && start_own_case();
      const bool answered = answer_a_worker();
      const bool reaped = own_ > 0 && reap_own_case();
      if (!started && !answered && !reaped) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    report_.interrupted = stop_.load();
    return report_;
  }

 private:
  int take() {
    if (stop_ || next_ >= todo_.size()) return -1;
    return static_cast<int>(todo_[next_++]);
  }

  void record(std::size_t j, int code) {
    const bool done = code == 0 && case_state(jobs_[j].dir, jobs_[j].scene_text) == CaseState::done;
    (done ? report_.ran : report_.failed).push_back(j);
    if (on_finished_) on_finished_(j, done ? 0 : (code == 0 ? 1 : code), done);
  }

  bool start_own_case() {
    const int t = take();
    if (t < 0) return false;
    own_job_ = static_cast<std::size_t>(t);
    try {
      prepare_case(jobs_[own_job_]);
      own_ = spawn(command_(jobs_[own_job_], threads_), jobs_[own_job_].dir / "log.txt");
      if (on_finished_) on_finished_(own_job_, -1, false);
    } catch (const std::exception& e) {
      std::ofstream(jobs_[own_job_].dir / "log.txt", std::ios::app) << "campaign: " << e.what() << "\n";
      record(own_job_, 127);
    }
    return true;
  }

  // A worker that asks for a case gets the next one, or -1 when there is none (and it stops).
  bool answer_a_worker() {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagReady, MPI_COMM_WORLD, &flag, &st);
    if (!flag) return false;
    int msg[2];
    MPI_Recv(msg, 2, MPI_INT, st.MPI_SOURCE, kTagReady, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (msg[0] >= 0) record(static_cast<std::size_t>(msg[0]), msg[1]);
    const int t = take();
    MPI_Send(&t, 1, MPI_INT, st.MPI_SOURCE, kTagTask, MPI_COMM_WORLD);
    if (t >= 0 && on_finished_) on_finished_(static_cast<std::size_t>(t), -1, false);
    if (t < 0) --workers_left_;
    return true;
  }

  bool reap_own_case() {
    int status = 0;
    if (::waitpid(own_, &status, WNOHANG) != own_) return false;
    own_ = -1;
    forwarded_ = false;
    record(own_job_, exit_code_of(status));
    return true;
  }

  const std::vector<CaseJob>& jobs_;
  const std::vector<std::size_t>& todo_;
  const int threads_;
  const CaseCommand& command_;
  const CaseFinished& on_finished_;
  std::atomic<bool>& stop_;
  RunReport report_;
  std::size_t next_ = 0;
  int workers_left_;
  pid_t own_ = -1;  // rank 0's own case, while it runs
  std::size_t own_job_ = 0;
  bool forwarded_ = false;  // the stop was passed on to it
};

}  // namespace

RunReport run_mpi(const MpiSession& mpi, const std::vector<CaseJob>& jobs, const std::vector<std::size_t>& todo,
                  int threads, const CaseCommand& command, const CaseFinished& on_finished, std::atomic<bool>& stop) {
  if (mpi.rank() != 0) return serve_as_worker(mpi, jobs, threads, command, stop);
  return Dispatcher(mpi, jobs, todo, threads, command, on_finished, stop).run();
}

#else  // no MPI

MpiSession::MpiSession() {
  throw InputError("--mpi: this hscell was built without MPI (install libopenmpi-dev and reconfigure)");
}
MpiSession::~MpiSession() = default;
void MpiSession::barrier() const {}
int MpiSession::broadcast(int value) const { return value; }
RunReport run_mpi(const MpiSession&, const std::vector<CaseJob>&, const std::vector<std::size_t>&, int,
                  const CaseCommand&, const CaseFinished&, std::atomic<bool>&) {
  return {};
}

#endif

}  // namespace hscell::campaign
