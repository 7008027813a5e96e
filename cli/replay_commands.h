// `medea dump`, `medea verify` and `medea diff`: thin wrappers over replay/dump.h,
// replay/verify.h and replay/diff.h that print the library's reports and choose the exit code.
// Exit codes: 0 as the command defines success, 1 a difference, 2 bad input (a log that cannot
// be read, a bad flag, a corrupt log). Documented in docs/replay.md.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace medea {

struct DumpCommandOptions {
  std::string log_path;
  std::optional<std::string> kinds;  // "birth,reception"; none: every kind
  std::optional<std::int64_t> from;
  std::optional<std::int64_t> to;
  bool header = false;
};
// 0 (a truncated log too, with a note on err); 2 if the log cannot be read or is corrupt.
int DumpCommand(const DumpCommandOptions& options, std::ostream& out, std::ostream& err);

struct VerifyCommandOptions {
  std::string log_path;
  std::vector<std::string> overrides;  // --set key=value
  unsigned jobs = 1;                   // --jobs N
  std::optional<std::uint32_t> from_generation;  // --from G
  std::optional<std::uint32_t> to_generation;    // --to G
};
int VerifyCommand(const VerifyCommandOptions& options, std::ostream& out, std::ostream& err);

struct DiffCommandOptions {
  std::string path_a;
  std::string path_b;
  std::size_t drift_checkpoints = 10;
};
int DiffCommand(const DiffCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace medea
