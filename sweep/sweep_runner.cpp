#include "sweep/sweep_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <thread>

#include "sweep/sweep_layout.h"

namespace medea {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kPollInterval = std::chrono::milliseconds(50);
constexpr auto kTerminalRedraw = std::chrono::milliseconds(250);
constexpr auto kStopGrace = std::chrono::seconds(5);

volatile sig_atomic_t g_stop_signal = 0;

void OnStopSignal(int signal) { g_stop_signal = signal; }

// Installs the stop handlers for the lifetime of the object, restoring the old ones after.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction action = {};
    action.sa_handler = OnStopSignal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ = {};
  struct sigaction old_term_ = {};
};

void WriteMarker(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text << "\n";
}

// Starts `program args...` with stdout and stderr into files in `dir`. Returns the pid, or -1.
pid_t Spawn(const std::string& program, const std::vector<std::string>& args,
            const std::filesystem::path& dir) {
  const std::string out_path = (dir / kRunStdoutName).string();
  const std::string err_path = (dir / kRunStderrName).string();
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid != 0) return pid;
  // The child: die with the sweep, whatever kills it.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(126);
  signal(SIGINT, SIG_DFL);
  signal(SIGTERM, SIG_DFL);
  const int null_fd = open("/dev/null", O_RDONLY);
  const int out_fd = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int err_fd = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (null_fd < 0 || out_fd < 0 || err_fd < 0) _exit(126);
  dup2(null_fd, STDIN_FILENO);
  dup2(out_fd, STDOUT_FILENO);
  dup2(err_fd, STDERR_FILENO);
  execv(program.c_str(), argv.data());
  const std::string message = "medea sweep: cannot start " + program + ": " + std::strerror(errno) + "\n";
  ssize_t ignored = write(STDERR_FILENO, message.data(), message.size());
  (void)ignored;
  _exit(127);
}

std::string Duration(double seconds) {
  const auto s = static_cast<long long>(seconds + 0.5);
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

std::string StatusText(int status) {
  if (WIFEXITED(status)) return fmt::format("exit {}", WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return fmt::format("signal {}", WTERMSIG(status));
  return "unknown";
}

struct Running {
  const SweepRun* run = nullptr;
  Clock::time_point start;
};

// A run to do: from scratch, or on from the last snapshot of the log a killed run left.
struct ToDo {
  const SweepRun* run = nullptr;
  bool resume = false;
};

// One local sweep while it runs: the runs to do, the children running, the counts, and the
// status line. Run() starts runs up to the job limit, reaps the ones that end and reports now
// and then, until every run has ended or a stop signal came.
class LocalSweep {
 public:
  LocalSweep(const SweepSpec& spec, const SweepRunnerOptions& options, std::ostream& out,
             std::ostream& err)
      : spec_(spec), options_(options), out_(out), err_(err), root_(spec.out_dir) {}

  // Picks this slice's runs, skipping those complete already.
  void Select(const std::vector<SweepRun>& runs);
  void Run();
  // After a stop signal: ends the running children (SIGTERM, then SIGKILL after a grace).
  void StopRunning();
  void PrintTotals() const;
  SweepRunnerResult& result() { return result_; }

 private:
  void StartRuns();
  void Start(const ToDo& todo);
  void Reap(pid_t pid, int status);
  void ReportFailure(const SweepRun& run, int status, const std::filesystem::path& dir);
  void Report();
  void ClearStatus();
  std::string StatusLine() const;

  const SweepSpec& spec_;
  const SweepRunnerOptions& options_;
  std::ostream& out_;
  std::ostream& err_;
  const std::filesystem::path root_;
  SweepRunnerResult result_;
  std::vector<ToDo> todo_;
  std::size_t next_ = 0;
  std::uint64_t resumed_ = 0;  // runs of todo_ that go on from a snapshot
  std::map<pid_t, Running> running_;
  Clock::time_point start_;  // when Run() began
  Clock::time_point last_report_;
  double finished_seconds_ = 0;  // total duration of the runs that ended
  std::uint64_t finished_ = 0;
  bool status_shown_ = false;
};

void LocalSweep::Select(const std::vector<SweepRun>& runs) {
  for (const SweepRun& run : runs) {
    if (run.index % options_.tasks != options_.task) continue;
    ++result_.selected;
    const std::string dir = (root_ / run.dir).string();
    const bool complete = SweepRunIncomplete(dir, run.seed).empty();
    if (complete && RunMatches(spec_, run, dir)) {
      ++result_.skipped;
      continue;
    }
    if (complete) {
      fmt::print(err_, "sweep: {}: complete but made by another medea or scenario: running it again\n",
                 run.dir);
    }
    const bool resume = !complete && RunResumable(spec_, run, dir);
    resumed_ += resume ? 1 : 0;
    todo_.push_back(ToDo{&run, resume});
  }
  fmt::print(out_, "sweep: {} runs{}: {} complete already, {} to run{} on {} job{}\n", result_.selected,
             options_.tasks > 1 ? fmt::format(" in task {} of {}", options_.task, options_.tasks) : "",
             result_.skipped, todo_.size(),
             resumed_ > 0 ? fmt::format(" ({} from the snapshot a stopped run left)", resumed_) : "",
             options_.jobs, options_.jobs == 1 ? "" : "s");
  out_.flush();
}

void LocalSweep::Run() {
  start_ = last_report_ = Clock::now();
  while ((next_ < todo_.size() || !running_.empty()) && g_stop_signal == 0) {
    StartRuns();
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running_.count(pid) != 0) {
      Reap(pid, status);
      continue;
    }
    std::this_thread::sleep_for(kPollInterval);
    Report();
  }
  ClearStatus();
}

void LocalSweep::StartRuns() {
  while (next_ < todo_.size() && running_.size() < options_.jobs && g_stop_signal == 0) {
    Start(todo_[next_++]);
  }
}

void LocalSweep::Start(const ToDo& todo) {
  const SweepRun& run = *todo.run;
  const std::filesystem::path dir = root_ / run.dir;
  std::error_code ec;
  if (todo.resume) {
    std::filesystem::remove(dir / kRunExitName, ec);  // the marker of the run that was stopped
  } else {
    std::filesystem::remove_all(dir, ec);  // what a run left without a snapshot is of no use
    std::filesystem::create_directories(dir, ec);
  }
  const std::vector<std::string> args =
      todo.resume ? std::vector<std::string>{"run", "--resume", dir.string(), "--quiet"}
                  : RunArguments(spec_, run, dir.string());
  const pid_t pid = ec ? -1 : Spawn(options_.program, args, dir);
  if (pid < 0) {
    ClearStatus();
    fmt::print(err_, "medea sweep: run {} (point {}: {}, seed {}) could not start: {}\n", run.index,
               run.point, PointLabel(spec_, run), run.seed, ec ? ec.message() : std::strerror(errno));
    ++result_.failed;
    ++finished_;
    return;
  }
  WriteMarker(dir / kRunStartedName, fmt::format("{} {}", HostName(), pid));
  running_[pid] = Running{&run, Clock::now()};
}

void LocalSweep::Reap(pid_t pid, int status) {
  const Running r = running_[pid];
  running_.erase(pid);
  const std::filesystem::path dir = root_ / r.run->dir;
  if (g_stop_signal != 0 && !(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
    // Ctrl-C reaches the children too: one that died of it was interrupted, not failed.
    WriteMarker(dir / kRunExitName, "interrupted");
    return;
  }
  WriteMarker(dir / kRunExitName, StatusText(status));
  finished_seconds_ += std::chrono::duration<double>(Clock::now() - r.start).count();
  ++finished_;
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 &&
                  SweepRunIncomplete(dir.string(), r.run->seed).empty();
  if (ok) {
    ++result_.done;
  } else {
    ++result_.failed;
    ReportFailure(*r.run, status, dir);
  }
}

void LocalSweep::ReportFailure(const SweepRun& run, int status, const std::filesystem::path& dir) {
  ClearStatus();
  const std::string stderr_path = (dir / kRunStderrName).string();
  std::string last = LastLine(stderr_path);
  if (last.empty()) last = "(nothing on stderr)";
  fmt::print(err_, "medea sweep: run {} failed (point {}: {}, seed {}): {}: {}\n  stderr: {}\n",
             run.index, run.point, PointLabel(spec_, run), run.seed, StatusText(status), last,
             stderr_path);
  err_.flush();
}

// A status line redrawn in place on a terminal, else a plain line every report_every_seconds.
void LocalSweep::Report() {
  const Clock::time_point now = Clock::now();
  if (options_.terminal && now - last_report_ >= kTerminalRedraw) {
    err_ << "\r\033[K" << StatusLine();
    err_.flush();
    status_shown_ = true;
    last_report_ = now;
  } else if (!options_.terminal &&
             std::chrono::duration<double>(now - last_report_).count() >= options_.report_every_seconds) {
    fmt::print(err_, "{}\n", StatusLine());
    err_.flush();
    last_report_ = now;
  }
}

void LocalSweep::ClearStatus() {
  if (status_shown_) err_ << "\r\033[K";
  status_shown_ = false;
}

std::string LocalSweep::StatusLine() const {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  const std::uint64_t left = todo_.size() - finished_;
  std::string eta = "time left unknown";
  if (finished_ > 0 && left > 0) {
    const double per_run = finished_seconds_ / static_cast<double>(finished_);
    const double slots = static_cast<double>(std::min<std::uint64_t>(options_.jobs, left));
    eta = "about " + Duration(per_run * static_cast<double>(left) / slots) + " left";
  } else if (left == 0) {
    eta = "finishing";
  }
  return fmt::format("sweep: {}/{} done, {} running, {} failed; {} elapsed, {}",
                     result_.skipped + result_.done, result_.selected, running_.size(),
                     result_.failed, Duration(elapsed), eta);
}

void LocalSweep::StopRunning() {
  result_.interrupted = true;
  fmt::print(err_, "medea sweep: stopping ({}): ending {} running run{}\n", strsignal(g_stop_signal),
             running_.size(), running_.size() == 1 ? "" : "s");
  for (const auto& [pid, r] : running_) kill(pid, SIGTERM);
  const Clock::time_point deadline = Clock::now() + kStopGrace;
  while (!running_.empty()) {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      if (auto it = running_.find(pid); it != running_.end()) {
        WriteMarker(root_ / it->second.run->dir / kRunExitName, "interrupted");
        running_.erase(it);
      }
      continue;
    }
    if (pid < 0 && errno == ECHILD) break;
    if (Clock::now() > deadline) {
      for (const auto& [p, r] : running_) kill(p, SIGKILL);
    }
    std::this_thread::sleep_for(kPollInterval);
  }
}

void LocalSweep::PrintTotals() const {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  const std::uint64_t not_run = result_.selected - result_.skipped - result_.done - result_.failed;
  fmt::print(out_, "sweep: {} runs: {} complete already, {} done, {} failed{} in {}\n",
             result_.selected, result_.skipped, result_.done, result_.failed,
             result_.interrupted ? fmt::format(", {} not run (interrupted)", not_run) : "",
             Duration(elapsed));
}

}  // namespace

std::string SelfExecutable() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("/proc/self/exe") : self.string();
}

SweepRunnerResult RunSweepLocally(const SweepSpec& spec, const std::vector<SweepRun>& runs,
                                  const SweepRunnerOptions& options, std::ostream& out,
                                  std::ostream& err) {
  LocalSweep sweep(spec, options, out, err);
  sweep.Select(runs);
  StopSignals signals;
  sweep.Run();
  if (g_stop_signal != 0) sweep.StopRunning();
  sweep.PrintTotals();
  return sweep.result();
}

}  // namespace medea
