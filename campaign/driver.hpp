#pragma once
// `hscell campaign`: expand, run what is not done (locally, over MPI, or as a Slurm job array),
// gather the tables, run the fits and models, draw the figures.
#include <atomic>
#include <filesystem>
#include <string>

#include "campaign/runner.hpp"

namespace hscell::campaign {

struct CampaignOptions {
  fs::path file;
  std::string scale = "quick";
  fs::path out;           // default runs/<name>-<scale>
  int jobs = 0;           // local processes at once; 0: the cores
  int threads = 0;        // OpenMP threads per case; 0: 1 when cases run side by side, else the cores
  bool mpi = false;       // distribute over MPI ranks (MPI_Init happens here)
  bool emit_slurm = false;
  bool run = true;        // false: gather, post-process and plot only
  bool plot = true;
  bool dry_run = false;   // list the cases and their state, run nothing
  bool quiet = false;
  fs::path hscell_exe;    // the binary for cases, fits and models (default /proc/self/exe)
  CaseCommand command;    // what a case runs (default: hscell run); tests inject a fake
  fs::path figures;       // figure scripts folder (default: figures_dir())
};

// Exit code: 0 all cases done (and post-processing attempted), 1 some case failed, 130
// interrupted (`stop` turned true). InputError for a bad campaign file or options.
int run_campaign(const CampaignOptions& opts, std::atomic<bool>& stop);

}  // namespace hscell::campaign
