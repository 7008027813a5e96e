// The `medea` program: a subcommand per action, each a thin layer over one library function, so
// that tests can do what a command does without a process.
//
// How a subcommand is added (follow this for the next one):
//  1. The command itself: cli/NAME_command.{h,cpp} with a NameCommandOptions struct of plain
//     fields and `int NameCommand(const NameCommandOptions&, std::ostream& out, std::ostream& err)`
//     that calls the library, prints, and returns the exit code (0; 1 a failure while running;
//     2 bad input). No CLI11 there, so tests call it without a process.
//  2. Its flags: `void AddNameCommand(CLI::App& app, CommandAction& chosen)`, declared in
//     cli/commands.h and defined in the cli/commands_*.cpp of its group (commands_log.cpp: one
//     run and its log; commands_sweep.cpp: many runs; a new group gets a new file). It adds the
//     subcommand and binds its flags to an options struct held by shared_ptr, and in the
//     subcommand's callback sets `chosen` to a lambda that finishes the options (isatty, negated
//     flags) and calls NameCommand with std::cout and std::cerr.
//  3. One line below calling AddNameCommand.
// CLI11 is header-only and slow to compile: only this file and the commands_*.cpp files include
// it, so a new command goes into an existing group file unless it starts a new group.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "cli/help_text.h"
#include "engine/sensors.h"
#include "engine/simulation.h"

// MEDEA_SENSING_KERNEL (4, avx2, avx512) forces a sensing kernel, for measuring and testing each
// one; every kernel gives the same readings, so runs and logs do not change.
bool ChooseSensingKernel() {
  const char* key = std::getenv("MEDEA_SENSING_KERNEL");
  if (key == nullptr || *key == '\0') return true;
  medea::Result<medea::SensingKernel> forced = medea::ForceSensingKernel(key);
  if (!forced) std::cerr << "medea: MEDEA_SENSING_KERNEL: " << forced.error() << "\n";
  return forced.ok();
}

int main(int argc, char** argv) {
  if (!ChooseSensingKernel()) return 2;
  CLI::App app{
      "medea: a deterministic discrete-event simulator of mEDEA (minimal Environment-driven\n"
      "Distributed Evolutionary Adaptation) for swarms of e-puck-like robots."};
  app.set_version_flag("--version",
                       std::string("medea ") + medea::kEngineVersion + " (sensing kernel: " +
                           medea::SensingKernelName(medea::ActiveSensingKernel()) + ")");
  app.require_subcommand(1);
  medea::CommandAction chosen;
  medea::AddRunCommand(app, chosen);
  medea::AddDumpCommand(app, chosen);
  medea::AddVerifyCommand(app, chosen);
  medea::AddDiffCommand(app, chosen);
  medea::AddGenealogyCommand(app, chosen);
  medea::AddBattleCommand(app, chosen);
  medea::AddViewCommand(app, chosen);
  medea::AddFrameCommand(app, chosen);
  medea::AddExportCommand(app, chosen);
  medea::AddColumnsCommand(app, chosen);
  medea::AddConsensusCommand(app, chosen);
  medea::AddGenomesCommand(app, chosen);
  medea::AddTrackCommand(app, chosen);
  medea::AddSweepCommand(app, chosen);
  medea::AddCollectCommand(app, chosen);
  medea::AddPlotCommand(app, chosen);
  medea::UsePlainPlaceholders(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return chosen ? chosen() : 2;
}
