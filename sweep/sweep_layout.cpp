#include "sweep/sweep_layout.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "engine/simulation.h"
#include "events/log_reader.h"
#include "runs/run_directory.h"
#include "runs/scenario_files.h"
#include "scenario/scenario_text.h"
#include "sweep/sweep_file.h"

namespace medea {

bool RunMatches(const SweepSpec& spec, const SweepRun& run, const std::string& run_dir) {
  Result<ScenarioSpec> scenario = LoadScenarioFile(spec.scenario_path, RunOverrides(spec, run));
  if (!scenario) return false;
  Result<std::unique_ptr<LogReader>> reader =
      LogReader::Open((std::filesystem::path(run_dir) / kRunLogName).string());
  if (!reader) return false;
  const LogHeader& header = (*reader)->header();
  return header.seed == run.seed && header.engine_version == kEngineVersion &&
         header.scenario_hash == ScenarioTextHash(CanonicalScenarioText(*scenario));
}

bool RunResumable(const SweepSpec& spec, const SweepRun& run, const std::string& run_dir) {
  const std::filesystem::path dir(run_dir);
  if (!RunMatches(spec, run, run_dir)) return false;
  Result<LogIndex> index = IndexLog((dir / kRunLogName).string());
  if (!index || index->status.end == LogEnd::kComplete || index->snapshots.empty()) return false;
  Result<std::string> scenario = ReadTextFile((dir / kRunScenarioName).string());
  return scenario && *scenario == index->header.scenario_text;
}

std::string SweepRunIncomplete(const std::string& run_dir, std::uint64_t seed) {
  const std::filesystem::path dir(run_dir);
  Result<std::string> exit_text = ReadTextFile((dir / kRunExitName).string());
  if (!exit_text) return "its process has not ended";
  const std::string status = exit_text->substr(0, exit_text->find_last_not_of(" \t\r\n") + 1);
  if (status != "exit 0") return "its process ended with " + status;
  if (!RunIsComplete(run_dir)) return "its log has no trailer or it has no outcome.csv";
  Result<std::unique_ptr<LogReader>> reader = LogReader::Open((dir / kRunLogName).string());
  Result<std::string> scenario = ReadTextFile((dir / kRunScenarioName).string());
  if (!reader || !scenario) return "its log or scenario.toml cannot be read";
  const LogHeader& header = (*reader)->header();
  if (header.seed != seed) return fmt::format("its log is of seed {}, not {}", header.seed, seed);
  if (header.engine_version != kEngineVersion) {
    return "its log was written by medea " + header.engine_version;
  }
  if (header.scenario_hash != ScenarioTextHash(*scenario)) {
    return "its log is of another scenario than its scenario.toml";
  }
  return "";
}

namespace {

// Writes through a temporary file and a rename, so that a reader (another SLURM task starting
// at the same moment, status, collect) sees the old text or the new one, never a part; and
// leaves the file alone when it holds the text already.
Result<Ok> WriteFile(const std::filesystem::path& path, const std::string& text) {
  if (Result<std::string> old = ReadTextFile(path.string()); old && *old == text) return Ok{};
  const std::filesystem::path temp =
      path.string() + ".tmp-" + HostName() + "-" + std::to_string(getpid());
  std::ofstream out(temp, std::ios::binary);
  out << text;
  out.close();
  std::error_code ec;
  if (out) std::filesystem::rename(temp, path, ec);
  if (!out || ec) {
    std::filesystem::remove(temp, ec);
    return Error{"cannot write " + path.string()};
  }
  return Ok{};
}

}  // namespace

Result<Ok> PrepareSweepDir(const SweepSpec& spec, const std::vector<SweepRun>& runs) {
  Result<std::string> text = ReadTextFile(spec.path);
  if (!text) return Error{text.error()};
  const std::filesystem::path out(spec.out_dir);
  std::error_code ec;
  std::filesystem::create_directories(out / "runs", ec);
  if (ec) return Error{"cannot create " + (out / "runs").string() + ": " + ec.message()};
  const std::filesystem::path copy = out / kSweepCopyName;
  if (std::filesystem::exists(copy, ec)) {
    Result<std::string> old = ReadTextFile(copy.string());
    if (old && *old != *text) {
      return Error{copy.string() + " is the copy of a different sweep file than " + spec.path +
                   "; a resumed sweep must be the same sweep (give it another out directory)"};
    }
  }
  if (Result<Ok> w = WriteFile(copy, *text); !w) return w;
  return WriteFile(out / kPointsName, PointsCsv(spec, runs));
}

Result<std::unique_ptr<SweepDirLock>> SweepDirLock::Acquire(const std::string& out_dir) {
  const std::string path = (std::filesystem::path(out_dir) / "sweep.lock").string();
  const int fd = open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return Error{"cannot open " + path};
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    close(fd);
    return Error{"another medea sweep is running into " + out_dir + " (it holds " + path +
                 "); wait for it to end or stop it"};
  }
  return std::unique_ptr<SweepDirLock>(new SweepDirLock(fd));
}

SweepDirLock::~SweepDirLock() { close(fd_); }

std::string LastLine(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::string last;
  while (std::getline(in, line)) {
    // A progress display may have left carriage returns: keep what follows the last one.
    if (const std::size_t cr = line.find_last_of('\r'); cr != std::string::npos) line = line.substr(cr + 1);
    if (line.find_first_not_of(" \t") != std::string::npos) last = line;
  }
  return last;
}

std::string HostName() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

}  // namespace medea
