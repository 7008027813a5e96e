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

}  // namespace

std::string SelfExecutable() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("/proc/self/exe") : self.string();
}

SweepRunnerResult RunSweepLocally(const SweepSpec& spec, const std::vector<SweepRun>& runs,
                                  const SweepRunnerOptions& options, std::ostream& out,
                                  std::ostream& err) {
  SweepRunnerResult result;
  const std::filesystem::path root(spec.out_dir);
  std::vector<const SweepRun*> todo;
  for (const SweepRun& run : runs) {
    if (run.index % options.tasks != options.task) continue;
    ++result.selected;
    const std::string dir = (root / run.dir).string();
    if (RunIsComplete(dir) && RunMatches(spec, run, dir)) {
      ++result.skipped;
    } else {
      if (RunIsComplete(dir)) {
        fmt::print(err, "sweep: {}: complete but made by another medea or scenario: running it again\n",
                   run.dir);
      }
      todo.push_back(&run);
    }
  }
  fmt::print(out, "sweep: {} runs{}: {} complete already, {} to run on {} job{}\n", result.selected,
             options.tasks > 1 ? fmt::format(" in task {} of {}", options.task, options.tasks) : "",
             result.skipped, todo.size(), options.jobs, options.jobs == 1 ? "" : "s");
  out.flush();

  StopSignals signals;
  const Clock::time_point start = Clock::now();
  Clock::time_point last_report = start;
  double finished_seconds = 0;  // total duration of the runs that ended
  std::uint64_t finished = 0;
  std::map<pid_t, Running> running;
  std::size_t next = 0;
  bool status_shown = false;

  auto clear_status = [&] {
    if (status_shown) err << "\r\033[K";
    status_shown = false;
  };
  auto status_line = [&] {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const std::uint64_t left = todo.size() - finished;
    std::string eta = "time left unknown";
    if (finished > 0 && left > 0) {
      const double per_run = finished_seconds / static_cast<double>(finished);
      const double slots = static_cast<double>(std::min<std::uint64_t>(options.jobs, left));
      eta = "about " + Duration(per_run * static_cast<double>(left) / slots) + " left";
    } else if (left == 0) {
      eta = "finishing";
    }
    return fmt::format("sweep: {}/{} done, {} running, {} failed; {} elapsed, {}",
                       result.skipped + result.done, result.selected, running.size(), result.failed,
                       Duration(elapsed), eta);
  };

  while ((next < todo.size() || !running.empty()) && g_stop_signal == 0) {
    while (next < todo.size() && running.size() < options.jobs && g_stop_signal == 0) {
      const SweepRun& run = *todo[next++];
      const std::filesystem::path dir = root / run.dir;
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);  // an incomplete run starts from scratch
      std::filesystem::create_directories(dir, ec);
      const pid_t pid = ec ? -1 : Spawn(options.program, RunArguments(spec, run, dir.string()), dir);
      if (pid < 0) {
        clear_status();
        fmt::print(err, "medea sweep: run {} (point {}: {}, seed {}) could not start: {}\n", run.index,
                   run.point, PointLabel(spec, run), run.seed, ec ? ec.message() : std::strerror(errno));
        ++result.failed;
        ++finished;
        continue;
      }
      WriteMarker(dir / kRunStartedName, fmt::format("{} {}", HostName(), pid));
      running[pid] = Running{&run, Clock::now()};
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid) != 0) {
      const Running r = running[pid];
      running.erase(pid);
      const std::filesystem::path dir = root / r.run->dir;
      if (g_stop_signal != 0 && !(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
        // Ctrl-C reaches the children too: one that died of it was interrupted, not failed.
        WriteMarker(dir / kRunExitName, "interrupted");
        continue;
      }
      WriteMarker(dir / kRunExitName, StatusText(status));
      finished_seconds += std::chrono::duration<double>(Clock::now() - r.start).count();
      ++finished;
      const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && RunIsComplete(dir.string());
      if (ok) {
        ++result.done;
      } else {
        ++result.failed;
        clear_status();
        const std::string stderr_path = (dir / kRunStderrName).string();
        std::string last = LastLine(stderr_path);
        if (last.empty()) last = "(nothing on stderr)";
        fmt::print(err, "medea sweep: run {} failed (point {}: {}, seed {}): {}: {}\n  stderr: {}\n",
                   r.run->index, r.run->point, PointLabel(spec, *r.run), r.run->seed,
                   StatusText(status), last, stderr_path);
        err.flush();
      }
      continue;
    }
    std::this_thread::sleep_for(kPollInterval);
    const Clock::time_point now = Clock::now();
    if (options.terminal && now - last_report >= kTerminalRedraw) {
      err << "\r\033[K" << status_line();
      err.flush();
      status_shown = true;
      last_report = now;
    } else if (!options.terminal &&
               std::chrono::duration<double>(now - last_report).count() >= options.report_every_seconds) {
      fmt::print(err, "{}\n", status_line());
      err.flush();
      last_report = now;
    }
  }
  clear_status();

  if (g_stop_signal != 0) {
    result.interrupted = true;
    fmt::print(err, "medea sweep: stopping ({}): ending {} running run{}\n", strsignal(g_stop_signal),
               running.size(), running.size() == 1 ? "" : "s");
    for (const auto& [pid, r] : running) kill(pid, SIGTERM);
    const Clock::time_point deadline = Clock::now() + kStopGrace;
    while (!running.empty()) {
      int status = 0;
      const pid_t pid = waitpid(-1, &status, WNOHANG);
      if (pid > 0) {
        if (auto it = running.find(pid); it != running.end()) {
          WriteMarker(root / it->second.run->dir / kRunExitName, "interrupted");
          running.erase(it);
        }
        continue;
      }
      if (pid < 0 && errno == ECHILD) break;
      if (Clock::now() > deadline) {
        for (const auto& [p, r] : running) kill(p, SIGKILL);
      }
      std::this_thread::sleep_for(kPollInterval);
    }
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  fmt::print(out, "sweep: {} runs: {} complete already, {} done, {} failed{} in {}\n", result.selected,
             result.skipped, result.done, result.failed,
             result.interrupted ? fmt::format(", {} not run (interrupted)",
                                              result.selected - result.skipped - result.done - result.failed)
                                : "",
             Duration(elapsed));
  return result;
}

}  // namespace medea
