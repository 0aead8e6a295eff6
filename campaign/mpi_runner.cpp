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

namespace {
constexpr int kTagReady = 1;  // worker -> master: {finished case or -1, its exit code}
constexpr int kTagTask = 2;   // master -> worker: case index, or -1 for stop
}  // namespace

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

RunReport run_mpi(const MpiSession& mpi, const std::vector<CaseJob>& jobs, const std::vector<std::size_t>& todo,
                  int threads, const CaseCommand& command, const CaseFinished& on_finished, std::atomic<bool>& stop) {
  RunReport report;
  auto record = [&](std::size_t j, int code) {
    const bool done = code == 0 && case_state(jobs[j].dir, jobs[j].scene_text) == CaseState::done;
    (done ? report.ran : report.failed).push_back(j);
    if (on_finished) on_finished(j, done ? 0 : (code == 0 ? 1 : code), done);
  };

  if (mpi.rank() != 0) {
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
  std::size_t next = 0;
  int workers_left = mpi.size() - 1;
  pid_t own = -1;
  std::size_t own_job = 0;
  bool forwarded = false;
  auto take = [&]() -> int {
    if (stop || next >= todo.size()) return -1;
    return static_cast<int>(todo[next++]);
  };
  while (workers_left > 0 || own > 0 || (!stop && next < todo.size())) {
    bool busy = false;
    if (stop && own > 0 && !forwarded) {
      ::kill(own, SIGINT);
      forwarded = true;
    }
    if (own < 0) {
      int t = take();
      if (t >= 0) {
        own_job = static_cast<std::size_t>(t);
        try {
          prepare_case(jobs[own_job]);
          own = spawn(command(jobs[own_job], threads), jobs[own_job].dir / "log.txt");
          if (on_finished) on_finished(own_job, -1, false);
        } catch (const std::exception& e) {
          std::ofstream(jobs[own_job].dir / "log.txt", std::ios::app) << "campaign: " << e.what() << "\n";
          record(own_job, 127);
        }
        busy = true;
      }
    }
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagReady, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      int msg[2];
      MPI_Recv(msg, 2, MPI_INT, st.MPI_SOURCE, kTagReady, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (msg[0] >= 0) record(static_cast<std::size_t>(msg[0]), msg[1]);
      int t = take();
      MPI_Send(&t, 1, MPI_INT, st.MPI_SOURCE, kTagTask, MPI_COMM_WORLD);
      if (t >= 0 && on_finished) on_finished(static_cast<std::size_t>(t), -1, false);
      if (t < 0) --workers_left;
      busy = true;
    }
    if (own > 0) {
      int status = 0;
      pid_t r = ::waitpid(own, &status, WNOHANG);
      if (r == own) {
        int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
        own = -1;
        forwarded = false;
        record(own_job, code);
        busy = true;
      }
    }
    if (!busy) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  report.interrupted = stop.load();
  return report;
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
