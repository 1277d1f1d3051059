// Running the report's tools (pdflatex, gnuplot) with posix_spawnp: the program is looked up on
// PATH as execvp does, stdin is /dev/null and stdout and stderr go to a log file.
#pragma once

#include <string>
#include <vector>

namespace locogen::cli::report {

struct Job {
  std::vector<std::string> argv;  ///< argv[0]: a program name (searched on PATH) or a path
  std::string log;                ///< stdout and stderr go here (absolute path)
};

/// How a job ended.
struct JobResult {
  bool found = true;   ///< false: the program is not on PATH (or not executable)
  int exit_code = -1;  ///< its exit code; -1 if it was killed by a signal, 127 if it did not start
};

/// Runs the jobs in `cwd` (the current directory if empty), at most `parallel` at a time. Throws
/// std::runtime_error if no process can be created (out of processes or memory).
std::vector<JobResult> RunAll(const std::vector<Job>& jobs, const std::string& cwd, int parallel);

/// Whether `program` can be started: runs `program --version` with its output discarded.
bool CanStart(const std::string& program);

/// The gnuplot to run: "gnuplot" on PATH, else /usr/bin/gnuplot. Throws std::runtime_error
/// ("gnuplot not found: install gnuplot-nox") if neither starts.
std::string FindGnuplot();

}  // namespace locogen::cli::report
