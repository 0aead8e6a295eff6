#pragma once
// Cases over MPI ranks, dynamically: rank 0 hands out case indices one at a time, a rank that
// finishes asks for the next. Rank 0 runs cases too (its own child process, polled between
// messages). Every case is still a child process, so the results are those of a local run.
#include <atomic>
#include <memory>
#include <vector>

#include "campaign/runner.hpp"

namespace hscell::campaign {

class MpiSession {
 public:
  MpiSession();  // MPI_Init (throws when hscell was built without MPI)
  ~MpiSession();  // MPI_Finalize
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  void barrier() const;
  // Rank 0's value on every rank.
  int broadcast(int value) const;

 private:
  int rank_ = 0, size_ = 1;
};

// `todo`: indices into `jobs` (read on rank 0 only). The report is complete on rank 0; other
// ranks return what they ran themselves. `on_finished` is called on rank 0 for every case.
RunReport run_mpi(const MpiSession& mpi, const std::vector<CaseJob>& jobs, const std::vector<std::size_t>& todo,
                  int threads, const CaseCommand& command, const CaseFinished& on_finished, std::atomic<bool>& stop);

}  // namespace hscell::campaign
