#include "report/process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <utility>

extern char** environ;

namespace locogen::cli::report {
namespace {

/// The exit code of a job whose program was found but could not be executed (as a shell has it).
constexpr int kCannotExecute = 127;

/// Starts `job`; returns its pid, or 0 and sets `result` if it did not start.
pid_t Start(const Job& job, const std::string& cwd, JobResult& result) {
  std::vector<char*> argv;
  for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  if (::posix_spawn_file_actions_init(&actions) != 0) {
    throw std::runtime_error("report: cannot start " + job.argv[0] + " (fork failed)");
  }
  int err = cwd.empty() ? 0 : ::posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  if (err == 0) err = ::posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  if (err == 0) {
    err = ::posix_spawn_file_actions_addopen(&actions, 1, job.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  if (err == 0) err = ::posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  if (err == 0) err = ::posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  ::posix_spawn_file_actions_destroy(&actions);
  if (err == EAGAIN || err == ENOMEM) {
    throw std::runtime_error("report: cannot start " + job.argv[0] + " (fork failed)");
  }
  if (err != 0) {
    result.found = err != ENOENT && err != EACCES && err != ENOTDIR;
    result.exit_code = kCannotExecute;
    return 0;
  }
  return pid;
}

int WaitFor(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::vector<JobResult> RunAll(const std::vector<Job>& jobs, const std::string& cwd, int parallel) {
  std::vector<JobResult> results(jobs.size());
  std::vector<std::pair<pid_t, std::size_t>> running;
  std::size_t next = 0;
  while (next < jobs.size() || !running.empty()) {
    while (next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      const pid_t pid = Start(jobs[next], cwd, results[next]);
      if (pid > 0) running.emplace_back(pid, next);
      ++next;
    }
    if (running.empty()) continue;
    const auto [pid, index] = running.front();
    running.erase(running.begin());
    results[index].exit_code = WaitFor(pid);
  }
  return results;
}

bool CanStart(const std::string& program) { return RunAll({Job{{program, "--version"}, "/dev/null"}}, "", 1)[0].found; }

std::string FindGnuplot() {
  for (const char* program : {"gnuplot", "/usr/bin/gnuplot"}) {
    if (CanStart(program)) return program;
  }
  throw std::runtime_error("gnuplot not found: install gnuplot-nox");
}

}  // namespace locogen::cli::report
