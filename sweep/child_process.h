// Running another program and waiting for it (sbatch, squeue, gnuplot): the few lines of
// fork/exec that those commands share.
#pragma once

#include <string>
#include <vector>

namespace medea {

struct ChildResult {
  bool started = false;   // false: the program was not found or could not be run
  int exit_code = -1;     // its exit status (128 + N if killed by signal N)
  std::string output;     // its stdout, if captured
  std::string error;      // why it did not start
};

// Runs argv[0] (searched on PATH) with argv, in directory `cwd` (empty: this one). Captures
// stdout if `capture`; stderr goes to ours. Blocks until it ends.
ChildResult RunChild(const std::vector<std::string>& argv, const std::string& cwd, bool capture);

// True if `program` is found on PATH (or is a path to an executable).
bool ProgramOnPath(const std::string& program);

}  // namespace medea
