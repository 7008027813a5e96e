// `medea sweep`: runs a sweep file's runs on this machine's cores, or submits them as a SLURM
// job array. (`medea sweep status DIR`, its subcommand, is sweep/sweep_status.h's.)
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "sweep/sweep_slurm.h"

namespace medea {

struct SweepCommandOptions {
  std::string sweep_file;
  std::string out_dir;             // overrides the sweep file's out
  unsigned jobs = 0;               // 0: every core
  std::optional<std::uint64_t> task;  // --task I (with --tasks K): one slice
  std::uint64_t tasks = 0;
  bool slurm = false;
  bool dry_run = false;
  SlurmOptions slurm_options;      // program is filled in by the command
  bool terminal = false;           // stderr is a terminal
};

// Exit 0 when every run of the slice is complete (or the job was submitted), 1 if a run failed
// or the sweep was interrupted, 2 on bad input.
int SweepCommand(const SweepCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace medea
