// The `medea` program. Each subcommand parses its flags here and calls one library function, so
// that tests can do what a command does without a process; CLI11 is included in this file only
// because it is slow to compile.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/battle_command.h"
#include "cli/genealogy_command.h"
#include "cli/replay_commands.h"
#include "cli/run_command.h"
#include "cli/sweep_collect.h"
#include "cli/sweep_command.h"
#include "cli/sweep_plot.h"
#include "cli/view_command.h"
#include "engine/simulation.h"
#include "events/event.h"

namespace {

// CLI11 would read "-1" into an unsigned seed as 2^64 - 1 without a word.
const CLI::Validator kUnsignedInteger(
    [](std::string& value) -> std::string {
      if (!value.empty() && value.find_first_not_of("0123456789") == std::string::npos) return "";
      return "expected an integer >= 0, got " + value;
    },
    "UINT");

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "medea: a deterministic discrete-event simulator of mEDEA (minimal Environment-driven\n"
      "Distributed Evolutionary Adaptation) for swarms of e-puck-like robots."};
  app.set_version_flag("--version", std::string("medea ") + medea::kEngineVersion);
  app.require_subcommand(1);

  medea::RunCommandOptions run;
  CLI::App* run_cmd = app.add_subcommand(
      "run", "Run one scenario with one seed; print a line per generation and write\n"
             "indicators.csv, outcome.csv (survived or extinct), scenario.toml (the canonical\n"
             "scenario) and the event log run.mlog into --out. Exit 0; 1 if a file cannot be\n"
             "written; 2 on bad input.");
  run_cmd->add_option("scenario", run.scenario_path, "Scenario file (TOML), e.g. scenarios/two_suns.toml")
      ->required();
  run_cmd->add_option("--seed", run.seed, "Random seed (an integer from 0 to 2^64 - 1)")
      ->check(kUnsignedInteger)
      ->capture_default_str();
  run_cmd->add_option("--out", run.out_dir, "Output directory (created if needed)")->capture_default_str();
  run_cmd->add_option("--set", run.overrides,
                      "Override a scenario key, e.g. --set robots.count=80 --set medea.radio_radius=64;\n"
                      "repeatable; values use TOML syntax, bare words are strings");
  run_cmd->add_option("--generations", run.generations, "Number of generations (overrides run.generations)");
  run_cmd->add_option("--pose-every", run.pose_every, "Record robot poses every K steps (0: off)")
      ->capture_default_str();
  run_cmd->add_flag("--quiet,-q", run.quiet, "Do not print a line per generation");
  bool no_log = false;
  run_cmd->add_flag("--no-log", no_log, "Do not write the event log run.mlog");

  medea::DumpCommandOptions dump;
  CLI::App* dump_cmd = app.add_subcommand(
      "dump", "Print a log's events as stable text, one per line (what golden files hold).\n"
              "Exit 0; 2 if the log cannot be read or is corrupt (a truncated log is noted on\n"
              "stderr and exits 0).");
  dump_cmd->add_option("log", dump.log_path, "Log file, e.g. out/run.mlog")->required();
  std::string kind_names;
  for (int k = 0; k < medea::kEventKindCount; ++k) {
    kind_names += std::string(k == 0 ? "" : ", ") + std::string(medea::EventKindName(k));
  }
  dump_cmd->add_option("--kinds", dump.kinds, "Only these kinds, comma-separated: " + kind_names);
  dump_cmd->add_option("--from", dump.from, "Only events at time >= T (time units; a step is 1000)");
  dump_cmd->add_option("--to", dump.to, "Only events at time <= T");
  dump_cmd->add_flag("--header", dump.header, "Print the header first, as '#' lines");

  medea::VerifyCommandOptions verify;
  CLI::App* verify_cmd = app.add_subcommand(
      "verify", "Re-run the scenario and seed in a log's header and compare every event and\n"
                "checkpoint digest. Exit 0 identical, 1 divergent (the first divergent event\n"
                "is printed), 2 on errors or a corrupt log.");
  verify_cmd->add_option("log", verify.log_path, "Log file, e.g. out/run.mlog")->required();
  verify_cmd->add_option("--set", verify.overrides,
                         "Perturb the re-run: override a key of the logged scenario (what-if)");

  medea::DiffCommandOptions diff;
  CLI::App* diff_cmd = app.add_subcommand(
      "diff", "Compare two logs without re-running: header differences, the first divergent\n"
              "event, and the drift afterwards. Exit 0 identical, 1 different, 2 on errors.");
  diff_cmd->add_option("a", diff.path_a, "First log")->required();
  diff_cmd->add_option("b", diff.path_b, "Second log")->required();
  diff_cmd->add_option("--checkpoints", diff.drift_checkpoints,
                       "Checkpoints shown side by side after the divergence")
      ->capture_default_str();

  medea::GenealogyCommandOptions genealogy;
  CLI::App* genealogy_cmd = app.add_subcommand(
      "genealogy", "From a log alone: a summary of the genealogy (genomes, roots, lineages alive\n"
                   "at the end, the MRCA of the final population), the MRCA over time, lineages,\n"
                   "ALife standard and Newick exports, relatedness (docs/genealogy.md).\n"
                   "Exit 0; 1 if a file cannot be written; 2 on bad input.");
  genealogy_cmd->add_option("log", genealogy.log_path, "Log file, e.g. out/run.mlog")->required();
  genealogy_cmd->add_flag("--mrca", genealogy.mrca,
                          "MRCA of the living genomes at every generation boundary, as CSV, and\n"
                          "the median generations back over the last 10 generations");
  genealogy_cmd->add_option("--out", genealogy.mrca_out, "File for the --mrca CSV (default: stdout)");
  genealogy_cmd->add_option("--at", genealogy.at, "MRCA of the genomes living at time T (a step is 1000)");
  genealogy_cmd->add_option("--lineage", genealogy.lineage, "Ancestors of genome ID back to its root");
  genealogy_cmd->add_option("--alife", genealogy.alife_out, "Write the ALife data standard phylogeny CSV");
  genealogy_cmd->add_flag("--extant", genealogy.extant,
                          "With --alife: only genomes alive at the end and their ancestors");
  genealogy_cmd->add_option("--newick", genealogy.newick_out, "Write the extant tree as Newick");
  genealogy_cmd->add_option("--relatedness", genealogy.relatedness_out,
                            "Write genotypic distances per generation (in range, random pairs) as CSV");
  genealogy_cmd->add_option("--pairs", genealogy.pairs, "Random pairs per generation for --relatedness")
      ->capture_default_str();
  genealogy_cmd->add_option("--seed", genealogy.seed, "Seed of the random pairs (default: the log's seed)");
  genealogy_cmd->add_flag("--timing", genealogy.timing, "Print how long each phase took on stderr");

  medea::BattleCommandOptions battle;
  CLI::App* battle_cmd = app.add_subcommand(
      "battle", "The post-mortem battle experiment: one random genome from each source\n"
                "generation of a log, copies into every robot, mutation off, a run of the log's\n"
                "scenario; survival score = robots carrying a descendant of each at the end.\n"
                "Prints a CSV of scores per source generation. Exit 0; 2 on bad input.");
  battle_cmd->add_option("log", battle.log_path, "Log file of a finished run")->required();
  battle_cmd->add_option("--generations", battle.battle.generations,
                         "Source generations, comma-separated (default: 10 evenly spaced)")
      ->delimiter(',');
  battle_cmd->add_option("--battles", battle.battle.battles, "Number of battles")->capture_default_str();
  battle_cmd->add_option("--length", battle.battle.length, "Generations each battle runs")
      ->capture_default_str();
  battle_cmd->add_option("--seed", battle.battle.seed, "Seed of the battles")
      ->check(kUnsignedInteger)
      ->capture_default_str();
  battle_cmd->add_option("--jobs,-j", battle.battle.jobs, "Threads (results do not depend on it)")
      ->capture_default_str()
      ->check(CLI::Range(1u, 1024u));
  battle_cmd->add_option("--out", battle.out, "File for the summary CSV (default: stdout)");
  battle_cmd->add_option("--detail", battle.detail,
                         "File for one row per battle and source (seed, genome, score)");

  medea::SweepCommandOptions sweep;
  CLI::App* sweep_cmd = app.add_subcommand(
      "sweep", "Run every point x seed of a sweep file (docs/sweeps.md) as `medea run` processes on\n"
               "all cores, skipping complete runs (so it resumes); or submit them as a SLURM job\n"
               "array (--slurm); or `medea sweep status DIR`: done, running, failed, missing.\n"
               "Exit 0 all complete, 1 if a run failed or it was interrupted, 2 on bad input.");
  sweep_cmd->add_option("sweep", sweep.args, "SWEEP (a sweep file), or: status DIR")->required()->expected(1, 2);
  sweep_cmd->add_option("--jobs,-j", sweep.jobs, "Runs at a time (default: every core)");
  sweep_cmd->add_option("--out", sweep.out_dir, "Output directory (default: the sweep file's out)");
  sweep_cmd->add_option("--task", sweep.task, "Run only the runs with index % --tasks == TASK (what a SLURM array task runs)");
  sweep_cmd->add_option("--tasks", sweep.tasks, "Number of slices (with --task), or of SLURM array tasks (default: runs, at most 1000)");
  sweep_cmd->add_flag("--slurm", sweep.slurm, "Write OUT/slurm/sweep.sbatch, a SLURM job array, and submit it with sbatch");
  sweep_cmd->add_option("--partition", sweep.slurm_options.partition, "SLURM partition (--slurm)");
  sweep_cmd->add_option("--time", sweep.slurm_options.time, "SLURM time limit per array task, e.g. 02:00:00 (--slurm)");
  sweep_cmd->add_option("--cpus", sweep.slurm_options.cpus, "CPUs per array task; each runs that many runs at a time (--slurm)")
      ->capture_default_str()->check(CLI::Range(1u, 1024u));
  sweep_cmd->add_option("--max-running", sweep.slurm_options.max_running, "At most this many array tasks at once (--slurm)");
  sweep_cmd->add_option("--setup", sweep.slurm_options.setup,
                        "A shell line the batch script runs first, e.g. --setup 'module load gcc/12' (repeatable)");
  sweep_cmd->add_flag("--dry-run", sweep.dry_run, "With --slurm: write the batch script but do not submit it");

  medea::CollectOptions collect;
  CLI::App* collect_cmd = app.add_subcommand(
      "collect", "Merge a sweep's complete runs into DIR/table.csv (one row per run and generation)\n"
                 "and DIR/summary.csv (one row per run: outcome, medians of the last 10\n"
                 "generations, generations to the MRCA); rows in (point, seed) order.");
  collect_cmd->add_option("dir", collect.dir, "The sweep's output directory")->required();
  collect_cmd->add_option("--out", collect.table_path, "The per-generation table (default DIR/table.csv)");
  collect_cmd->add_option("--summary", collect.summary_path, "The per-run summary (default DIR/summary.csv)");
  bool no_mrca = false;
  collect_cmd->add_flag("--no-mrca", no_mrca, "Leave out the MRCA columns (they read every run.mlog)");

  medea::PlotOptions plot;
  CLI::App* plot_cmd = app.add_subcommand(
      "plot", "Draw a standard figure of a collected table with gnuplot: BASE.png and BASE.svg,\n"
              "with the data (BASE.dat) and the script (BASE.gp) beside them.");
  plot_cmd->add_option("table", plot.table_path, "table.csv or summary.csv from medea collect")->required();
  plot_cmd->add_option("--kind", plot.kind, "over-generations, success-vs-population or box")
      ->required()->check(CLI::IsMember({"over-generations", "success-vs-population", "box"}));
  plot_cmd->add_option("--y", plot.y, "The indicator (a column of the table)");
  plot_cmd->add_option("--x", plot.x, "The x column (default: generation; robots.count for success-vs-population)");
  plot_cmd->add_option("--group", plot.group, "One line per value of this column (success-vs-population: default medea.radio_radius)");
  plot_cmd->add_option("--out", plot.out_base, "Base name of the figures: BASE.png, BASE.svg")->required();
  plot_cmd->add_option("--width", plot.width, "Width in pixels")->capture_default_str();
  plot_cmd->add_option("--height", plot.height, "Height in pixels")->capture_default_str();

  medea::ViewCommandOptions view;
  CLI::App* view_cmd = app.add_subcommand(
      "view", "Re-run a log, checking it as it goes, and write its replay page: one HTML file\n"
              "with everything inside (no network), for Chromium or Firefox (docs/viewer.md).\n"
              "Exit 0; 1 if the re-run diverges from the log; 2 on bad input.");
  view_cmd->add_option("log", view.log_path, "Log file, e.g. out/run.mlog")->required();
  view_cmd->add_option("--out", view.out, "The page (default: view.html beside the log)");
  view_cmd->add_option("--from", view.from_generation, "First generation shown (default 0)");
  view_cmd->add_option("--to", view.to_generation, "Show up to the end of this generation (default: the last)");
  view_cmd->add_option("--every", view.every,
                       "Steps between frames (default: 1 if the page fits 20 MB, else the smallest that does)")
      ->check(CLI::PositiveNumber);

  medea::FrameCommandOptions frame;
  CLI::App* frame_cmd = app.add_subcommand(
      "frame", "The arena at one step of a logged run, as SVG in the replay page's colours.\n"
               "Exit 0; 1 if the re-run diverges from the log; 2 on bad input.");
  frame_cmd->add_option("log", frame.log_path, "Log file, e.g. out/run.mlog")->required();
  frame_cmd->add_option("--at", frame.at_step, "The step shown (0 to the run's last)")->required();
  frame_cmd->add_option("--out", frame.out, "The SVG file to write")->required();
  frame_cmd->add_option("--colour", frame.colour, "Robots coloured by state, lineage, sigma or energy")
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  if (run_cmd->parsed()) {
    run.progress = isatty(STDERR_FILENO) != 0 && !run.quiet;
    run.write_log = !no_log;
    return medea::RunCommand(run, std::cout, std::cerr);
  }
  if (dump_cmd->parsed()) return medea::DumpCommand(dump, std::cout, std::cerr);
  if (verify_cmd->parsed()) return medea::VerifyCommand(verify, std::cout, std::cerr);
  if (diff_cmd->parsed()) return medea::DiffCommand(diff, std::cout, std::cerr);
  if (genealogy_cmd->parsed()) return medea::GenealogyCommand(genealogy, std::cout, std::cerr);
  if (battle_cmd->parsed()) {
    battle.progress = isatty(STDERR_FILENO) != 0;
    return medea::BattleCommand(battle, std::cout, std::cerr);
  }
  if (sweep_cmd->parsed()) {
    sweep.terminal = isatty(STDERR_FILENO) != 0;
    return medea::SweepCommand(sweep, std::cout, std::cerr);
  }
  if (collect_cmd->parsed()) {
    collect.mrca = !no_mrca;
    return medea::CollectCommand(collect, std::cout, std::cerr);
  }
  if (view_cmd->parsed()) {
    view.progress = isatty(STDERR_FILENO) != 0;
    return medea::ViewCommand(view, std::cout, std::cerr);
  }
  if (frame_cmd->parsed()) return medea::FrameCommand(frame, std::cout, std::cerr);
  if (plot_cmd->parsed()) {
    if (plot.kind == "success-vs-population" && plot.y.empty()) plot.y = "outcome";
    return medea::PlotCommand(plot, std::cout, std::cerr);
  }
  return 2;
}
