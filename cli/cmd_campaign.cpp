// hscell campaign: a sweep of scenes, resumable, on one machine (--jobs), over MPI (--mpi) or as
// a Slurm job array (--emit-slurm); then its tables, fits, models and figures (campaign/).
#include <atomic>
#include <csignal>
#include <memory>

#include "campaign/driver.hpp"
#include "cli/commands.hpp"
#include "cli/option_checks.hpp"

namespace hscell::cli {
namespace {

std::atomic<bool> g_campaign_stop{false};
extern "C" void on_campaign_signal(int) { g_campaign_stop.store(true); }

}  // namespace

void add_campaign_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<campaign::CampaignOptions>();
  auto* sub = app.add_subcommand("campaign", "Run a campaign (sweeps of scenes), resuming what is done; tables, fits, figures");
  sub->add_option("file", o->file, "campaign file (TOML), e.g. campaigns/study.toml")->required();
  sub->add_option("--scale", o->scale, "quick | medium | full (the scales the file defines)")->capture_default_str();
  sub->add_option("--out", o->out, "output folder (default runs/<name>-<scale>)");
  sub->add_option("--jobs", o->jobs, "cases at once on this machine (default: the cores)")->check(at_least_one("cases at once"));
  sub->add_option("--threads", o->threads, "OpenMP threads per case (default 1 when cases run side by side)")
      ->check(at_least_one("threads"));
  sub->add_flag("--mpi", o->mpi, "distribute the cases over MPI ranks (mpirun -np K hscell campaign FILE --mpi)");
  sub->add_flag("--emit-slurm", o->emit_slurm, "write a Slurm job array for the cases not done (OUT/slurm/) and stop");
  sub->add_flag("--dry-run", o->dry_run, "list the cases and their state; run nothing");
  sub->add_flag("!--no-run", o->run, "run no case: gather the tables, fit, model and plot what is done");
  sub->add_flag("!--no-plot", o->plot, "do not draw the figures");
  sub->add_option("--scripts", o->figures, "folder of the figure scripts (default: figures/ of the source or install)");
  sub->add_flag("--quiet", o->quiet, "no progress display");
  sub->callback([o, &exit_code] {
    g_campaign_stop = false;
    std::signal(SIGINT, on_campaign_signal);
    std::signal(SIGTERM, on_campaign_signal);
    std::signal(SIGHUP, on_campaign_signal);  // a closed terminal or ssh session
    exit_code = campaign::run_campaign(*o, g_campaign_stop);
  });
}

}  // namespace hscell::cli
