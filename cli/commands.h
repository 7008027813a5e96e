// The registration of the `medea` subcommands (see main.cpp for the pattern). Each Add*Command
// adds one subcommand and its flags to the app; when the subcommand is the one parsed, it sets
// `chosen` to the action main() runs: the command's library function with the parsed flags,
// returning the exit code. CLI11 is slow to compile, so only main.cpp and the commands_*.cpp
// files that define these functions include it; this header declares CLI::App alone.
#pragma once

#include <functional>

namespace CLI {
class App;
}

namespace medea {

using CommandAction = std::function<int()>;

// cli/commands_log.cpp: one run and its log.
void AddRunCommand(CLI::App& app, CommandAction& chosen);
void AddDumpCommand(CLI::App& app, CommandAction& chosen);
void AddVerifyCommand(CLI::App& app, CommandAction& chosen);
void AddDiffCommand(CLI::App& app, CommandAction& chosen);
void AddGenealogyCommand(CLI::App& app, CommandAction& chosen);
void AddBattleCommand(CLI::App& app, CommandAction& chosen);
void AddViewCommand(CLI::App& app, CommandAction& chosen);
void AddFrameCommand(CLI::App& app, CommandAction& chosen);
void AddExportCommand(CLI::App& app, CommandAction& chosen);
void AddColumnsCommand(CLI::App& app, CommandAction& chosen);
void AddConsensusCommand(CLI::App& app, CommandAction& chosen);
void AddGenomesCommand(CLI::App& app, CommandAction& chosen);
void AddTrackCommand(CLI::App& app, CommandAction& chosen);

// cli/commands_sweep.cpp: many runs (docs/sweeps.md).
void AddSweepCommand(CLI::App& app, CommandAction& chosen);
void AddCollectCommand(CLI::App& app, CommandAction& chosen);
void AddPlotCommand(CLI::App& app, CommandAction& chosen);

}  // namespace medea
