#include "tools/fleetmap/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "shared/common/errors.hpp"

extern char** environ;

namespace fleetmap::cli {

namespace fs = std::filesystem;

namespace {

// VmHWM of /proc/<pid>/status in MiB (0 when unreadable, e.g. the process has ended).
double PeakRssMiB(const std::string& pid) {
  std::ifstream status("/proc/" + pid + "/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::atof(line.c_str() + 6) / 1024.0;
  return 0.0;
}

}  // namespace

ChildProcess::ChildProcess(std::string name, const std::vector<std::string>& argv,
                           const std::string& log_path)
    : name_(std::move(name)), launcher_hwm_mib_(PeakRssMiB("self")) {
  const int log = open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) throw InputError(log_path, "cannot open the log file of " + name_);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, log, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, log, STDERR_FILENO);
  // Nothing else of this process reaches the child: the launcher's own DDS sockets (its monitor
  // participant) would otherwise stay open in every planner and agent, holding its ports.
  posix_spawn_file_actions_addclosefrom_np(&actions, STDERR_FILENO + 1);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int error = posix_spawn(&pid_, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(log);
  if (error != 0) {
    pid_ = -1;
    throw InputError(argv.front(), "cannot start " + name_ + ": " + std::strerror(error));
  }
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !Poll()) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
}

std::optional<int> ChildProcess::Poll() {
  if (status_ || pid_ <= 0) return status_;
  int raw = 0;
  struct rusage usage {};
  sampled_hwm_mib_ = std::max(sampled_hwm_mib_, PeakRssMiB(std::to_string(pid_)));
  if (wait4(pid_, &raw, WNOHANG, &usage) != pid_) return std::nullopt;
  const double ru_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;
  max_rss_mib_ =
      ru_mib > launcher_hwm_mib_ + 0.5 || sampled_hwm_mib_ <= 0.0 ? ru_mib : sampled_hwm_mib_;
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  cpu_seconds_ = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  return status_;
}

std::optional<int> ChildProcess::WaitFor(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (auto s = Poll()) return s;
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void ChildProcess::Signal(int signal) const {
  if (pid_ > 0 && !status_) kill(pid_, signal);
}

int ChildProcess::Stop(std::chrono::milliseconds grace) {
  for (const int signal : {SIGINT, SIGTERM}) {
    if (auto s = Poll()) return *s;
    Signal(signal);
    if (auto s = WaitFor(grace)) return *s;
  }
  Signal(SIGKILL);
  return WaitFor(std::chrono::seconds(5)).value_or(128 + SIGKILL);
}

std::string FindProgram(const std::string& name, const std::string& flag) {
  if (!flag.empty()) {
    if (!fs::exists(flag)) throw InputError(flag, "program not found");
    return flag;
  }
  std::vector<fs::path> tried;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path dir = self.parent_path();
    // Build tree: build/<preset>/tools/fleetmap/fleetmap -> build/<preset>/<name>/<name>.
    const std::string subdir = name == "central_planner" ? "central_planner" : "robot_agent";
    tried.push_back(dir / ".." / ".." / subdir / name);
    tried.push_back(dir / name);
  }
  for (const fs::path& p : tried)
    if (fs::exists(p)) return fs::weakly_canonical(p).string();
  if (const char* path = std::getenv("PATH")) {
    std::stringstream dirs(path);
    for (std::string d; std::getline(dirs, d, ':');) {
      const fs::path p = fs::path(d) / name;
      if (!d.empty() && fs::exists(p)) return p.string();
    }
  }
  std::string where;
  for (const fs::path& p : tried) where += " " + p.string();
  throw ConfigError("cannot find the " + name + " program (looked at" + where +
                    " and $PATH); build it or pass its path");
}

}  // namespace fleetmap::cli
