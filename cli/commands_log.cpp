// The flags of the commands on one run and its log: run, dump, verify, diff, genealogy, battle,
// view, frame, export, columns, consensus, genomes and track.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "cli/battle_command.h"
#include "cli/consensus_command.h"
#include "cli/commands.h"
#include "cli/export_command.h"
#include "cli/flag_checks.h"
#include "cli/genealogy_command.h"
#include "cli/genomes_command.h"
#include "cli/replay_commands.h"
#include "cli/run_command.h"
#include "cli/track_command.h"
#include "cli/view_command.h"
#include "events/event.h"

namespace medea {

void AddRunCommand(CLI::App& app, CommandAction& chosen) {
  auto run = std::make_shared<RunCommandOptions>();
  auto no_log = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "run", "Run one scenario with one seed; print a line per generation and write\n"
             "indicators.csv, outcome.csv (survived or extinct), scenario.toml (the canonical\n"
             "scenario) and the event log run.mlog into --out. Exit 0; 1 if a file cannot be\n"
             "written; 2 on bad input.");
  CLI::Option* scenario = cmd->add_option(
      "scenario", run->scenario_path, "Scenario file (TOML), e.g. scenarios/two_suns.toml");
  CLI::Option* resume = cmd->add_option(
      "--resume", run->resume_dir,
      "Go on with the stopped or killed run in DIR from its log's last snapshot, to the files\n"
      "an uninterrupted run writes (no scenario, --seed or --set: the log has them)");
  resume->excludes(scenario);
  CLI::Option* from = cmd->add_option(
      "--from", run->branch_from,
      "A what-if branch of the run logged in LOG: go on from its snapshot at or before\n"
      "generation --at, with the keys --set changes, into --out (the parent's seed)");
  from->excludes(scenario)->excludes(resume);
  cmd->add_option("--at", run->branch_at, "The generation a --from branch starts at")
      ->check(IntegerOf<std::uint32_t>())
      ->needs(from);
  cmd->add_option("--seed", run->seed, "Random seed (an integer from 0 to 2^64 - 1)")
      ->check(IntegerOf<std::uint64_t>())
      ->capture_default_str();
  cmd->add_option("--out", run->out_dir, "Output directory (created if needed)")->capture_default_str();
  cmd->add_option("--set", run->overrides,
                  "Override a scenario key, e.g. --set robots.count=80 --set medea.radio_radius=64;\n"
                  "repeatable; values use TOML syntax, bare words are strings");
  cmd->add_option("--generations", run->generations, "Number of generations (overrides run.generations)")
      ->check(IntegerOf<std::uint32_t>());
  cmd->add_option("--pose-every", run->pose_every,
                  "Record robot poses every K steps and at the run's end (0: off)")
      ->check(IntegerOf<std::uint32_t>())
      ->capture_default_str();
  cmd->add_flag("--quiet,-q", run->quiet,
                "Do not print a line per generation (a terminal keeps its progress line)");
  auto no_progress = std::make_shared<bool>(false);
  cmd->add_flag("--no-progress", *no_progress, "No progress line on a terminal either");
  cmd->add_flag("--no-log", *no_log, "Do not write the event log run.mlog");
  cmd->callback([run, no_log, no_progress, cmd, &chosen] {
    chosen = [run, no_log, no_progress, cmd] {
      if (run->resume_dir.empty() && run->scenario_path.empty() && run->branch_from.empty()) {
        std::cerr << "medea run: a scenario file is required (or --resume DIR, or --from LOG)\n";
        return 2;
      }
      if (!run->branch_from.empty() &&
          (cmd->count("--at") == 0 || cmd->count("--seed") > 0 || cmd->count("--pose-every") > 0 ||
           *no_log)) {
        std::cerr << "medea run: --from LOG needs --at G, and takes the parent's seed and pose "
                     "sampling and writes a log: it cannot be combined with --seed, "
                     "--pose-every or --no-log\n";
        return 2;
      }
      if (!run->resume_dir.empty() &&
          (!run->overrides.empty() || run->generations || cmd->count("--seed") > 0 ||
           cmd->count("--out") > 0 || cmd->count("--pose-every") > 0 || *no_log)) {
        std::cerr << "medea run: --resume takes the run's own scenario, seed and files; it "
                     "cannot be combined with --seed, --set, --generations, --out, --pose-every "
                     "or --no-log\n";
        return 2;
      }
      run->progress = isatty(STDERR_FILENO) != 0 && !*no_progress;
      run->write_log = !*no_log;
      return RunCommand(*run, std::cout, std::cerr);
    };
  });
}

void AddDumpCommand(CLI::App& app, CommandAction& chosen) {
  auto dump = std::make_shared<DumpCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "dump", "Print a log's events as stable text, one per line (what golden files hold).\n"
              "Exit 0; 2 if the log cannot be read or is corrupt (a truncated log is noted on\n"
              "stderr and exits 0).");
  cmd->add_option("log", dump->log_path, "Log file, e.g. out/run.mlog")->required();
  std::string kind_names;
  for (int k = 0; k < kEventKindCount; ++k) {
    kind_names += std::string(k == 0 ? "" : ", ") + std::string(EventKindName(k));
  }
  cmd->add_option("--kinds", dump->kinds, "Only these kinds, comma-separated: " + kind_names);
  cmd->add_option("--from", dump->from, "Only events at time >= T (time units; a step is 1000)")
      ->check(IntegerOf<std::int64_t>());
  cmd->add_option("--to", dump->to, "Only events at time <= T")
      ->check(IntegerOf<std::int64_t>());
  cmd->add_flag("--header", dump->header, "Print the header first, as '#' lines");
  cmd->callback([dump, &chosen] {
    chosen = [dump] { return DumpCommand(*dump, std::cout, std::cerr); };
  });
}

void AddVerifyCommand(CLI::App& app, CommandAction& chosen) {
  auto verify = std::make_shared<VerifyCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "verify", "Re-run the scenario and seed in a log's header and compare every event and\n"
                "checkpoint digest. Exit 0 identical, 1 divergent (the first divergent event\n"
                "is printed), 2 on errors or a corrupt log.");
  cmd->add_option("log", verify->log_path, "Log file, e.g. out/run.mlog")->required();
  cmd->add_option("--set", verify->overrides,
                  "Perturb the re-run: override a key of the logged scenario (what-if)");
  cmd->add_option("--jobs,-j", verify->jobs,
                  "Check the stretches between the log's snapshots on N threads at once\n"
                  "(the same verdict and first divergent event as one thread)")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  cmd->add_option("--from", verify->from_generation,
                  "Check from the last snapshot at or before generation G (needs snapshots)");
  cmd->add_option("--to", verify->to_generation,
                  "Check up to the end of generation G (needs snapshots)");
  cmd->callback([verify, &chosen] {
    chosen = [verify] { return VerifyCommand(*verify, std::cout, std::cerr); };
  });
}

void AddDiffCommand(CLI::App& app, CommandAction& chosen) {
  auto diff = std::make_shared<DiffCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "diff", "Compare two logs without re-running: header differences, the first divergent\n"
              "event, and the drift afterwards. Exit 0 identical, 1 different, 2 on errors.");
  cmd->add_option("a", diff->path_a, "First log")->required();
  cmd->add_option("b", diff->path_b, "Second log")->required();
  cmd->add_option("--checkpoints", diff->drift_checkpoints,
                  "Checkpoints shown side by side after the divergence")
      ->check(IntegerOf<std::uint32_t>())
      ->capture_default_str();
  cmd->callback([diff, &chosen] {
    chosen = [diff] { return DiffCommand(*diff, std::cout, std::cerr); };
  });
}

void AddGenealogyCommand(CLI::App& app, CommandAction& chosen) {
  auto genealogy = std::make_shared<GenealogyCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "genealogy", "From a log alone: a summary of the genealogy (genomes, roots, lineages alive\n"
                   "at the end, the MRCA of the final population), the MRCA over time, lineages,\n"
                   "ALife standard and Newick exports, relatedness (docs/genealogy.md).\n"
                   "Exit 0; 1 if a file cannot be written; 2 on bad input.");
  cmd->add_option("log", genealogy->log_path, "Log file, e.g. out/run.mlog")->required();
  cmd->add_flag("--mrca", genealogy->mrca,
                "MRCA of the living genomes at every generation boundary, as CSV, and\n"
                "the median generations back over the last 10 generations");
  cmd->add_option("--out", genealogy->csv_out,
                  "File for the --mrca or --lineage CSV (default: stdout, without the summary)");
  CLI::Option* at = cmd->add_option("--at", genealogy->at,
                                    "MRCA of the genomes living at time T (a step is 1000); printed "
                                    "without the summary")
                        ->check(IntegerOf<std::int64_t>());
  cmd->add_option("--at-generation", genealogy->at_generation,
                  "The same at the start of generation G (time G x lifetime: the --mrca row G)")
      ->check(IntegerOf<std::uint32_t>())
      ->excludes(at);
  cmd->add_option("--lineage", genealogy->lineage, "Ancestors of genome ID back to its root")
      ->check(IntegerOf<std::int64_t>());
  // The options of one output need it: alone they would be ignored without a word.
  CLI::Option* alife = cmd->add_option("--alife", genealogy->alife_out,
                                       "Write the ALife data standard phylogeny CSV");
  cmd->add_flag("--extant", genealogy->extant,
                "With --alife: only genomes alive at the end and their ancestors")
      ->needs(alife);
  cmd->add_option("--newick", genealogy->newick_out, "Write the extant tree as Newick");
  CLI::Option* relatedness = cmd->add_option(
      "--relatedness", genealogy->relatedness_out,
      "Write genotypic distances per generation (in range, random pairs) as CSV");
  cmd->add_option("--pairs", genealogy->pairs, "Random pairs per generation for --relatedness")
      ->check(IntegerOf<std::uint32_t>())
      ->capture_default_str()
      ->needs(relatedness);
  cmd->add_option("--seed", genealogy->seed, "Seed of the random pairs (default: the log's seed)")
      ->check(IntegerOf<std::uint64_t>())
      ->needs(relatedness);
  cmd->add_flag("--timing", genealogy->timing, "Print how long each phase took on stderr");
  cmd->callback([genealogy, &chosen] {
    chosen = [genealogy] { return GenealogyCommand(*genealogy, std::cout, std::cerr); };
  });
}

void AddBattleCommand(CLI::App& app, CommandAction& chosen) {
  auto battle = std::make_shared<BattleCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "battle", "The post-mortem battle experiment: one random genome from each source\n"
                "generation of a log, copies into every robot, mutation off, a run of the log's\n"
                "scenario; survival score = robots carrying a descendant of each at the end.\n"
                "Prints a CSV of scores per source generation. Exit 0; 1 if --out or --detail\n"
                "cannot be written; 2 on bad input.");
  cmd->add_option("log", battle->log_path, "Log file of a finished run")->required();
  auto generations = std::make_shared<std::string>();
  cmd->add_option("--generations", *generations,
                  "Source generations, comma-separated (default: 10 evenly spaced)")
      ->check(IntegerListOf<std::uint32_t>())
      ->option_text("G,...");
  cmd->add_option("--battles", battle->battle.battles, "Number of battles")
      ->check(IntegerOf<std::uint32_t>())
      ->capture_default_str();
  cmd->add_option("--length", battle->battle.length, "Generations each battle runs")
      ->check(IntegerOf<std::uint32_t>())
      ->capture_default_str();
  cmd->add_option("--seed", battle->battle.seed, "Seed of the battles")
      ->check(IntegerOf<std::uint64_t>())
      ->capture_default_str();
  cmd->add_option("--jobs,-j", battle->battle.jobs, "Threads (results do not depend on it)")
      ->capture_default_str()
      ->check(CLI::Range(1u, 1024u));
  cmd->add_option("--out", battle->out, "File for the summary CSV (default: stdout)");
  cmd->add_option("--detail", battle->detail,
                  "File for one row per battle and source (seed, genome, score)");
  cmd->callback([battle, generations, &chosen] {
    chosen = [battle, generations] {
      if (!generations->empty()) {
        battle->battle.generations = IntegerList<std::uint32_t>(*generations);
      }
      battle->progress = isatty(STDERR_FILENO) != 0;
      return BattleCommand(*battle, std::cout, std::cerr);
    };
  });
}

void AddViewCommand(CLI::App& app, CommandAction& chosen) {
  auto view = std::make_shared<ViewCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view", "Re-run a log, checking it as it goes, and write its replay page: one HTML file\n"
              "with everything inside (no network), for Chromium or Firefox (docs/viewer.md).\n"
              "Exit 0; 1 if the re-run diverges from the log or the page cannot be written;\n"
              "2 on bad input.");
  cmd->add_option("log", view->log_path, "Log file, e.g. out/run.mlog")->required();
  cmd->add_option("--out", view->out, "The page (default: view.html beside the log)");
  cmd->add_option("--from", view->from_generation, "First generation shown (default 0)")
      ->check(IntegerOf<std::uint32_t>());
  cmd->add_option("--to", view->to_generation,
                  "Show up to the end of this generation (default: the last)")
      ->check(IntegerOf<std::uint32_t>());
  cmd->add_option("--every", view->every,
                  "Steps between frames (default: 1 if the page fits 20 MB, else the smallest\n"
                  "that does)")
      ->check(IntegerOf<std::uint32_t>());
  cmd->callback([view, &chosen] {
    chosen = [view] {
      view->progress = isatty(STDERR_FILENO) != 0;
      return ViewCommand(*view, std::cout, std::cerr);
    };
  });
}

void AddFrameCommand(CLI::App& app, CommandAction& chosen) {
  auto frame = std::make_shared<FrameCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "frame", "The arena at one step of a logged run, as SVG in the replay page's colours.\n"
               "Exit 0; 1 if the re-run diverges from the log or the SVG cannot be written;\n"
               "2 on bad input.");
  cmd->add_option("log", frame->log_path, "Log file, e.g. out/run.mlog")->required();
  cmd->add_option("--at", frame->at_step, "The step shown (0 to the run's last)")
      ->required()
      ->check(IntegerOf<std::int64_t>());
  cmd->add_option("--out", frame->out, "The SVG file to write")->required();
  cmd->add_option("--colour", frame->colour,
                  "Robots coloured by state, lineage, sigma, energy, consensus region or genome "
                  "cluster")
      ->capture_default_str();
  cmd->callback([frame, &chosen] {
    chosen = [frame] { return FrameCommand(*frame, std::cout, std::cerr); };
  });
}

void AddExportCommand(CLI::App& app, CommandAction& chosen) {
  auto options = std::make_shared<ExportCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "export", "A log's events as tables, one per event kind, with the run's header, its\n"
                "indicators and the data dictionary (docs/columns.md), into a SQLite database\n"
                "and/or a folder of CSV files, for pandas, R or sqlite3. Missing values are NULL\n"
                "in SQLite and empty in CSV. Exit 0; 1 if an output cannot be written (nothing\n"
                "is left under its name); 2 on bad input.");
  cmd->add_option("log", options->log_path, "Log file, e.g. out/run.mlog")->required();
  cmd->add_option("--out", options->out, "The SQLite database to write, e.g. out/run.sqlite");
  cmd->add_option("--csv", options->csv_dir, "A folder to write the tables into as TABLE.csv");
  cmd->callback([options, &chosen] {
    chosen = [options] {
      options->progress = isatty(STDERR_FILENO) != 0;
      return ExportCommand(*options, std::cout, std::cerr);
    };
  });
}

void AddColumnsCommand(CLI::App& app, CommandAction& chosen) {
  auto options = std::make_shared<ColumnsCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "columns", "Print the data dictionary of medea export: every table and column, its type,\n"
                 "unit and meaning, as Markdown (docs/columns.md is this output). Exit 0; 1 if\n"
                 "--out cannot be written.");
  cmd->add_option("--out", options->out, "File to write (default: stdout)");
  cmd->callback([options, &chosen] {
    chosen = [options] { return ColumnsCommand(*options, std::cout, std::cerr); };
  });
}

void AddConsensusCommand(CLI::App& app, CommandAction& chosen) {
  auto consensus = std::make_shared<ConsensusCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "consensus", "Re-run a log, checking it as it goes, and classify where its active robots\n"
                   "stand relative to the sun: toward, away, double (two groups), misc or\n"
                   "extinction, at the end of each sun period and of the run (docs/consensus.md).\n"
                   "Prints a one-line verdict. Exit 0; 1 if the re-run diverges or --out cannot\n"
                   "be written; 2 on bad input.");
  cmd->add_option("log", consensus->log_path, "Log file, e.g. out/run.mlog")->required();
  cmd->add_option("--out", consensus->out,
                  "Write the classes as CSV (generation, class, shares per region, distances)");
  cmd->add_option("--threshold", consensus->thresholds,
                  "Set a threshold, e.g. --threshold near=0.2; repeatable; keys: near, far,\n"
                  "majority, group_link, group_share, stable (docs/consensus.md)");
  auto generations = std::make_shared<std::string>();
  cmd->add_option("--generations", *generations,
                  "Classify at the end of these generations, comma-separated (0-based)")
      ->check(IntegerListOf<std::uint32_t>())
      ->option_text("G,...");
  cmd->callback([consensus, generations, &chosen] {
    chosen = [consensus, generations] {
      if (!generations->empty()) consensus->generations = IntegerList<std::uint32_t>(*generations);
      return ConsensusCommand(*consensus, std::cout, std::cerr);
    };
  });
}

void AddGenomesCommand(CLI::App& app, CommandAction& chosen) {
  auto genomes = std::make_shared<GenomesCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "genomes", "Re-run a log, checking it as it goes, and map its genomes: with --pca, the\n"
                 "living genomes of every generation on the principal components of the run's,\n"
                 "the variance explained, the mean distance to the centroid, k-means clusters\n"
                 "of one generation with their distance to the sun, and a figure\n"
                 "(docs/genome_space.md). Exit 0; 1 if the re-run diverges or an output cannot\n"
                 "be written; 2 on bad input.");
  cmd->add_option("log", genomes->log_path, "Log file, e.g. out/run.mlog")->required();
  cmd->add_flag("--pca", genomes->pca, "Principal components, convergence and clusters");
  cmd->add_option("--out", genomes->out_base,
                  "Base of the outputs: BASE_pca.csv, BASE_variance.csv, BASE_centroid.csv,\n"
                  "BASE_clusters.csv, BASE.png, BASE.svg (default: genomes beside the log)");
  cmd->add_option("--clusters-at", genomes->clusters_at,
                  "Cluster the genomes of this generation (default: the last with 2 or more)")
      ->check(IntegerOf<std::uint32_t>());
  cmd->add_option("--k", genomes->k, "Clusters (default: the rule in docs/genome_space.md)")
      ->check(IntegerOf<std::uint32_t>());
  cmd->callback([genomes, &chosen] {
    chosen = [genomes] { return GenomesCommand(*genomes, std::cout, std::cerr); };
  });
}

void AddTrackCommand(CLI::App& app, CommandAction& chosen) {
  auto track = std::make_shared<TrackCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "track", "Re-run a log, checking it as it goes, and write one table of what the swarm did\n"
               "over time as CSV (docs/track.md): active robots per step, each robot's distance\n"
               "to the sun, chosen weights per robot and generation, or the restarts.\n"
               "Exit 0; 1 if the re-run diverges or --out cannot be written; 2 on bad input.");
  cmd->add_option("log", track->log_path, "Log file, e.g. out/run.mlog")->required();
  cmd->add_flag("--active", track->active, "Active robots at every step");
  cmd->add_flag("--sun-distance", track->sun_distance,
                "Every robot's distance to the current sun, every --every steps");
  cmd->add_option("--every", track->every,
                  "Steps between two sun-distance samples (default 10)")
      ->check(IntegerOf<std::uint32_t>());
  cmd->add_option("--weights", track->weights,
                  "Per robot and generation, the weight IN->OUT of its genome, e.g.\n"
                  "sun_bearing->rotation; repeatable, one column each");
  cmd->add_flag("--restarts", track->restarts, "Every restart: robot, step, generation");
  cmd->add_option("--out", track->out, "Write the CSV to this file (default: stdout)");
  cmd->callback([track, &chosen] {
    chosen = [track] { return TrackCommand(*track, std::cout, std::cerr); };
  });
}

}  // namespace medea
