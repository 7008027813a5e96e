// `medea battle LOG`: the post-mortem battle experiment (replay/battle.h, docs/genealogy.md).
// Prints the summary CSV (or writes it to --out) and, with --detail, one row per battle and source.
// Exit 0; 1 if an output file cannot be written; 2 on bad input (a log that cannot be read, a
// generation without births, fewer robots than sources).
#pragma once

#include <iosfwd>
#include <string>

#include "replay/battle.h"

namespace medea {

struct BattleCommandOptions {
  std::string log_path;
  BattleOptions battle;
  std::string out;     // summary CSV; empty: stdout
  std::string detail;  // per-battle CSV; empty: none
  bool progress = false;
};

int BattleCommand(const BattleCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace medea
