// The flags of the commands on many runs (docs/sweeps.md): sweep, collect, plot.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "cli/collect_sqlite_command.h"
#include "cli/commands.h"
#include "cli/flag_checks.h"
#include "cli/sweep_command.h"
#include "sweep/sweep_collect.h"
#include "sweep/sweep_plot.h"
#include "sweep/sweep_status.h"

namespace medea {

void AddSweepCommand(CLI::App& app, CommandAction& chosen) {
  auto sweep = std::make_shared<SweepCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run every point x seed of a sweep file (docs/sweeps.md) as `medea run` processes on\n"
               "all cores, skipping complete runs (so it resumes); or submit them as a SLURM job\n"
               "array (--slurm). `medea sweep status DIR`: how far a sweep is.\n"
               "Exit 0 all complete, 1 if a run failed or it was interrupted, 2 on bad input.");
  cmd->add_option("sweep", sweep->sweep_file, "The sweep file (TOML, docs/sweeps.md)");
  auto status_dir = std::make_shared<std::string>();
  CLI::App* status = cmd->add_subcommand(
      "status", "Count a sweep's runs that are done, running (with their hosts), failed (with\n"
                "the reason) and missing, from its output directory; with --slurm, the job's\n"
                "tasks in squeue too. Exit 0 all done, 1 otherwise, 2 if DIR is not a sweep's.");
  status->add_option("dir", *status_dir, "The sweep's output directory (the sweep file's out)")->required();
  status->callback([status_dir, &chosen] {
    chosen = [status_dir] { return SweepStatusCommand(*status_dir, std::cout, std::cerr); };
  });
  cmd->add_option("--jobs,-j", sweep->jobs, "Runs at a time (default: every core)")
      ->check(IntegerOf<unsigned>());
  cmd->add_option("--out", sweep->out_dir, "Output directory (default: the sweep file's out)");
  cmd->add_option("--task", sweep->task, "Run only the runs with index % --tasks == TASK (what a SLURM array task runs)")
      ->check(IntegerOf<std::uint64_t>());
  cmd->add_option("--tasks", sweep->tasks, "Number of slices (with --task), or of SLURM array tasks (default: runs, at most 1000)")
      ->check(IntegerOf<std::uint64_t>());
  cmd->add_flag("--slurm", sweep->slurm, "Write OUT/slurm/sweep.sbatch, a SLURM job array, and submit it with sbatch");
  SlurmOptions& slurm = sweep->slurm_options;
  cmd->add_option("--partition", slurm.partition, "SLURM partition (--slurm)");
  cmd->add_option("--time", slurm.time, "SLURM time limit per array task, e.g. 02:00:00 (--slurm)");
  cmd->add_option("--cpus", slurm.cpus, "CPUs per array task, 1 to 1024; each runs that many runs at a time (--slurm)")
      ->capture_default_str()->check(CLI::Range(1u, 1024u).description(""));
  cmd->add_option("--max-running", slurm.max_running, "At most this many array tasks at once (--slurm)")
      ->check(IntegerOf<std::uint64_t>());
  cmd->add_option("--setup", slurm.setup,
                  "A shell line the batch script runs first, e.g. --setup 'module load gcc/12' (repeatable)");
  cmd->add_flag("--dry-run", sweep->dry_run, "With --slurm: write the batch script but do not submit it");
  cmd->callback([sweep, status, cmd, &chosen] {
    if (status->parsed()) return;  // its own callback chose
    chosen = [sweep, cmd] {
      // Alone, --tasks would run every run as if it were not given.
      if (cmd->count("--tasks") > 0 && !sweep->task && !sweep->slurm) {
        std::cerr << "medea sweep: --tasks K needs --task I (run one slice) or --slurm (the "
                     "array's tasks)\n";
        return 2;
      }
      // Alone, the job array's options would be ignored by a local sweep that runs every run.
      for (const char* flag : {"--partition", "--time", "--cpus", "--max-running", "--setup",
                               "--dry-run"}) {
        if (cmd->count(flag) > 0 && !sweep->slurm) {
          std::cerr << "medea sweep: " << flag << " needs --slurm (it is an option of the SLURM "
                       "job array)\n";
          return 2;
        }
      }
      sweep->terminal = isatty(STDERR_FILENO) != 0;
      return SweepCommand(*sweep, std::cout, std::cerr);
    };
  });
}

void AddCollectCommand(CLI::App& app, CommandAction& chosen) {
  auto collect = std::make_shared<CollectOptions>();
  auto no_mrca = std::make_shared<bool>(false);
  auto no_consensus = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "collect", "Merge a sweep's complete runs into DIR/table.csv (one row per run and generation)\n"
                 "and DIR/summary.csv (one row per run: outcome, medians of the last 10\n"
                 "generations, generations to the MRCA, the final consensus class); rows in\n"
                 "(point, seed) order. Exit 0; 1 if no run is complete, a run's table is damaged\n"
                 "or a file cannot be written (the tables found are left as they were); 2 if DIR\n"
                 "is not a sweep's.");
  cmd->add_option("dir", collect->dir, "The sweep's output directory")->required();
  cmd->add_option("--out", collect->table_path, "The per-generation table (default DIR/table.csv)");
  cmd->add_option("--summary", collect->summary_path, "The per-run summary (default DIR/summary.csv)");
  cmd->add_flag("--no-mrca", *no_mrca, "Leave out the MRCA columns (they read every run.mlog)");
  auto sqlite = std::make_shared<std::string>();
  cmd->add_option("--sqlite", *sqlite,
                  "Also write the tables into one SQLite database: runs (run_id, point_id, seed,\n"
                  "every axis), generations and summary keyed by run_id, and columns");
  cmd->add_flag("--no-consensus", *no_consensus,
                "Leave out the consensus column (it re-runs every run.mlog: as long as the sweep)");
  cmd->callback([collect, no_mrca, no_consensus, sqlite, &chosen] {
    chosen = [collect, no_mrca, no_consensus, sqlite] {
      collect->mrca = !*no_mrca;
      collect->consensus = !*no_consensus;
      if (!sqlite->empty()) {
        // The directory by value: the options hold this function, so holding them back would
        // be a cycle of shared pointers, never freed.
        collect->before_publish = [dir = collect->dir, sqlite](const std::string& table,
                                                               const std::string& summary) {
          return CollectSqliteCommand(dir, table, summary, *sqlite, std::cout, std::cerr);
        };
      }
      return CollectCommand(*collect, std::cout, std::cerr);
    };
  });
}

void AddPlotCommand(CLI::App& app, CommandAction& chosen) {
  auto plot = std::make_shared<PlotOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "Draw a standard figure of a collected table with gnuplot: BASE.png, BASE.svg and\n"
              "BASE.pdf, with the data (BASE.dat) and the script (BASE.gp) beside them.");
  cmd->add_option("table", plot->table_path,
                  "table.csv or summary.csv from medea collect; final-positions: OUT/points.csv;\n"
                  "active, sun-distance, weights: a table of medea track")
      ->required();
  cmd->add_option("--kind", plot->kind,
                  "over-generations, success-vs-population, box, final-positions, or active,\n"
                  "sun-distance, weights (from medea track)")
      ->required()->check(CLI::IsMember({"over-generations", "success-vs-population", "box",
                                         "final-positions", "active", "sun-distance", "weights"}));
  cmd->add_option("--y", plot->y,
                  "The indicator (a column of the table); final-positions: orientation (default)\n"
                  "or distance");
  cmd->add_option("--x", plot->x, "The x column (default: generation; robots.count for success-vs-population)");
  cmd->add_option("--group", plot->group, "One line per value of this column (success-vs-population: default medea.radio_radius)");
  cmd->add_option("--where", plot->where,
                  "KEY=VALUE: only the rows whose KEY has this value (repeatable; 16 matches 16.0)");
  cmd->add_option("--facet", plot->facet, "One panel per value of this column");
  cmd->add_option("--pool", plot->pool,
                  "An axis of the sweep to pool over on purpose (repeatable); an axis that varies\n"
                  "and is not --x, --group, --facet or --pool is refused");
  cmd->add_option("--style", plot->style,
                  "screen (default: 800 x 500 px) or paper (one column, 3.5 x 2.5 in, 8 pt fonts,\n"
                  "the PNG at 300 dpi)")
      ->check(CLI::IsMember({"screen", "paper"}));
  cmd->add_option("--out", plot->out_base,
                  "BASE: BASE.png, BASE.svg and BASE.pdf; or FILE.png, FILE.svg or FILE.pdf: that one")
      ->required();
  // Cairo fails on a huge canvas after gnuplot has created the file: refused up front.
  cmd->add_option("--width", plot->width, "Width in pixels, 100 to 10000 (default: the style's)")
      ->check(CLI::Range(kPlotMinPixels, kPlotMaxPixels).description(""));
  cmd->add_option("--height", plot->height, "Height in pixels, 100 to 10000 (default: the style's)")
      ->check(CLI::Range(kPlotMinPixels, kPlotMaxPixels).description(""));
  cmd->callback([plot, &chosen] {
    chosen = [plot] {
      if (plot->kind == "success-vs-population" && plot->y.empty()) plot->y = "outcome";
      if (plot->kind == "final-positions" && plot->y.empty()) plot->y = "orientation";
      return PlotCommand(*plot, std::cout, std::cerr);
    };
  });
}

}  // namespace medea
