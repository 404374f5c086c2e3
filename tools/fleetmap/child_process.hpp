#pragma once
// A supervised child process of `fleetmap sim` (the planner and the agents): started with
// posix_spawn, its stdout and stderr appended to a log file, signalled and reaped with
// timeouts, killed by the destructor if still running so that no process outlives the
// launcher, whatever happens.
#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace fleetmap::cli {

class ChildProcess {
 public:
  // Starts argv[0] (a path) with `argv`; output to `log_path`. Throws fleetmap::InputError
  // naming the program when it cannot be started or the log cannot be opened.
  ChildProcess(std::string name, const std::vector<std::string>& argv,
               const std::string& log_path);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  const std::string& name() const { return name_; }
  pid_t pid() const { return pid_; }
  // The exit status once the child has ended (128 + signal when killed by one), else nullopt.
  std::optional<int> Poll();
  // Polls until the child ends or `timeout` passes.
  std::optional<int> WaitFor(std::chrono::milliseconds timeout);
  void Signal(int signal) const;
  // The child's peak resident set size in MiB, once it has ended. wait4's ru_maxrss is at least
  // the launcher's own high-water mark when the child was spawned (Linux keeps the pre-exec
  // mark, and posix_spawn shares the launcher's memory until exec), so when it is not above
  // that mark the peak of the child's own VmHWM, sampled at every Poll, is used instead.
  std::optional<double> MaxRssMiB() const { return max_rss_mib_; }
  // The child's user + system CPU time in seconds, once it has ended.
  std::optional<double> CpuSeconds() const { return cpu_seconds_; }
  // SIGINT, then SIGTERM after `grace`, then SIGKILL after another `grace`; returns the status.
  int Stop(std::chrono::milliseconds grace);

 private:
  std::string name_;
  pid_t pid_ = -1;
  std::optional<int> status_;
  std::optional<double> max_rss_mib_;
  double launcher_hwm_mib_ = 0.0;  // the launcher's VmHWM just before the spawn
  double sampled_hwm_mib_ = 0.0;   // the largest VmHWM of the child seen by Poll
  std::optional<double> cpu_seconds_;
};

// The path of a fleet program (`central_planner`, `robot_agent`): `flag` when given, else the
// build tree's location relative to this executable, else the same directory, else $PATH.
// Throws fleetmap::ConfigError listing where it looked.
std::string FindProgram(const std::string& name, const std::string& flag);

}  // namespace fleetmap::cli
