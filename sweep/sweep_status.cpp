#include "sweep/sweep_status.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string_view>

#include "runs/scenario_files.h"
#include "sweep/child_process.h"
#include "sweep/sweep_file.h"
#include "sweep/sweep_layout.h"

namespace medea {
namespace {

std::string Trimmed(const std::string& text) {
  const std::size_t end = text.find_last_not_of(" \t\r\n");
  return end == std::string::npos ? std::string() : text.substr(0, end + 1);
}

// The job's lines in squeue ("" if not submitted, squeue missing or the job has left the queue).
std::string QueueOf(const std::string& sweep_dir, std::string* job_id) {
  Result<std::string> id = ReadTextFile((std::filesystem::path(sweep_dir) / "slurm" / "job_id").string());
  if (!id) return "";
  *job_id = Trimmed(*id);
  if (!ProgramOnPath("squeue")) return "";
  const ChildResult r = RunChild({"squeue", "-h", "-j", *job_id, "-o", "%i %T"}, "", true);
  return r.started && r.exit_code == 0 ? r.output : "";
}

}  // namespace

Result<PointsTable> ReadPointsTable(const std::string& sweep_dir) {
  const std::string path = (std::filesystem::path(sweep_dir) / kPointsName).string();
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot read (is " + sweep_dir + " a sweep's output directory?)"};
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = SplitCsvLine(line);
  if (header.size() < 4 || header[0] != "run" || header[1] != "point" ||
      header[header.size() - 2] != "seed" || header.back() != "dir") {
    return Error{path + ":1: expected the header run,point,<parameters...>,seed,dir"};
  }
  PointsTable table;
  table.parameters.assign(header.begin() + 2, header.end() - 2);
  std::uint64_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    const std::vector<std::string> f = SplitCsvLine(line);
    if (f.size() != header.size()) {
      return Error{fmt::format("{}:{}: expected {} fields, got {}", path, line_number, header.size(), f.size())};
    }
    PointsRow row;
    try {
      row.run = std::stoull(f[0]);
      row.point = std::stoull(f[1]);
      row.seed = std::stoull(f[f.size() - 2]);
    } catch (const std::exception&) {
      return Error{fmt::format("{}:{}: expected integers in run, point and seed", path, line_number)};
    }
    row.values.assign(f.begin() + 2, f.end() - 2);
    row.dir = f.back();
    table.rows.push_back(std::move(row));
  }
  return table;
}

bool RunProcessRuns(long pid, const std::string& run_dir) {
  if (pid <= 0) return false;
  const std::filesystem::path proc = std::filesystem::path("/proc") / std::to_string(pid);
  // /proc/PID/stat: "PID (COMM) STATE ...", COMM may hold spaces and parentheses.
  Result<std::string> stat = ReadTextFile((proc / "stat").string());
  if (!stat) return false;
  const std::size_t paren = stat->rfind(')');
  if (paren == std::string::npos || paren + 2 >= stat->size()) return false;
  const char state = (*stat)[paren + 2];
  if (state == 'Z' || state == 'X' || state == 'x') return false;
  // The run's process was started with --out RUN_DIR: one argument ends with the run's own
  // two folders (runs/<point>/seed-<n>), however the sweep directory was spelt.
  const std::filesystem::path dir(run_dir);
  const std::string tail = (dir.parent_path().filename() / dir.filename()).string();
  Result<std::string> cmdline = ReadTextFile((proc / "cmdline").string());
  if (!cmdline) return false;
  std::size_t start = 0;
  while (start < cmdline->size()) {
    std::size_t end = cmdline->find('\0', start);
    if (end == std::string::npos) end = cmdline->size();
    const std::string_view arg(cmdline->data() + start, end - start);
    if (arg.size() >= tail.size() && arg.substr(arg.size() - tail.size()) == tail) return true;
    start = end + 1;
  }
  return false;
}

RunStatus StatusOfRun(const std::string& run_dir, std::uint64_t seed, bool queue_active) {
  const std::filesystem::path dir(run_dir);
  RunStatus status;
  const std::string incomplete = SweepRunIncomplete(run_dir, seed);
  if (incomplete.empty()) {
    status.state = RunState::kDone;
    return status;
  }
  Result<std::string> exit_text = ReadTextFile((dir / kRunExitName).string());
  if (exit_text) {
    const std::string text = Trimmed(*exit_text);
    if (text == "interrupted") return status;  // missing: to be run again
    status.state = RunState::kFailed;
    std::string last = LastLine((dir / kRunStderrName).string());
    if (text == "exit 0") last = incomplete;  // it exited 0, but its files are not whole
    status.detail = text + ": " + (last.empty() ? "(nothing on stderr)" : last) +
                    "\n  stderr: " + (dir / kRunStderrName).string();
    return status;
  }
  Result<std::string> started = ReadTextFile((dir / kRunStartedName).string());
  if (!started) return status;
  std::istringstream words(*started);
  std::string host;
  long pid = 0;
  words >> host >> pid;
  const bool here = host == HostName();
  const bool alive = here ? RunProcessRuns(pid, run_dir) : queue_active;
  if (alive) {
    status.state = RunState::kRunning;
    status.detail = "on " + host;
  }
  return status;
}

int SweepStatusCommand(const std::string& sweep_dir, std::ostream& out, std::ostream& err) {
  Result<PointsTable> table = ReadPointsTable(sweep_dir);
  if (!table) {
    err << "medea sweep status: " << table.error() << "\n";
    return 2;
  }
  std::string job_id;
  const std::string queue = QueueOf(sweep_dir, &job_id);
  const bool queue_active = !Trimmed(queue).empty();
  std::uint64_t counts[4] = {0, 0, 0, 0};
  std::string failures;
  for (const PointsRow& row : table->rows) {
    const RunStatus s =
        StatusOfRun((std::filesystem::path(sweep_dir) / row.dir).string(), row.seed, queue_active);
    ++counts[static_cast<int>(s.state)];
    if (s.state == RunState::kFailed) {
      std::string label;
      for (std::size_t i = 0; i < row.values.size(); ++i) {
        label += (i ? "," : "") + table->parameters[i] + "=" + row.values[i];
      }
      failures += fmt::format("failed: run {} (point {}: {}, seed {}): {}\n", row.run, row.point, label,
                              row.seed, s.detail);
    }
  }
  fmt::print(out, "{}: {} runs: {} done, {} running, {} failed, {} missing\n", sweep_dir,
             table->rows.size(), counts[0], counts[1], counts[2], counts[3]);
  out << failures;
  if (!job_id.empty()) {
    if (!ProgramOnPath("squeue")) {
      fmt::print(out, "slurm job {}: squeue not found, queue unknown\n", job_id);
    } else if (!queue_active) {
      fmt::print(out, "slurm job {}: not in the queue (finished or cancelled)\n", job_id);
    } else {
      std::uint64_t running = 0;
      std::uint64_t pending = 0;
      std::istringstream lines(queue);
      std::string id;
      std::string state;
      while (lines >> id >> state) (state == "RUNNING" ? running : pending) += 1;
      fmt::print(out, "slurm job {}: {} task line{} running, {} pending or other (squeue -j {})\n", job_id,
                 running, running == 1 ? "" : "s", pending, job_id);
    }
  }
  return counts[0] == table->rows.size() ? 0 : 1;
}

}  // namespace medea
