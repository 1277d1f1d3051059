#include "locogen/driver/derive_command.h"

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>
#include <string>
#include <system_error>
#include <thread>

#include <CLI/CLI.hpp>

#include "locogen/core/diagnostics.h"
#include "locogen/core/output_sink.h"
#include "locogen/driver/pipeline.h"

namespace locogen::gen {

namespace {
constexpr int kExitBadInput = 2;
constexpr int kExitInternalError = 1;

// Progress of a long derivation on stderr: after `first` seconds, and then every kEvery seconds
// while it runs, one line with the elapsed time and the stage in progress (a stage can take
// longer than the interval; the line then repeats it). A background thread, stopped on
// destruction; the stages report through Stage().
class ProgressReport {
 public:
  static constexpr std::chrono::seconds kEvery{2};

  ProgressReport(std::string program, double first)
      : program_(std::move(program)),
        start_(std::chrono::steady_clock::now()),
        first_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(first))),
        thread_([this] { Run(); }) {}
  ~ProgressReport() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  ProgressReport(const ProgressReport&) = delete;
  ProgressReport& operator=(const ProgressReport&) = delete;

  void Stage(const char* name) {
    std::lock_guard<std::mutex> lock(mutex_);
    stage_ = name;
  }

 private:
  void Run() {
    std::unique_lock<std::mutex> lock(mutex_);
    auto next = start_ + first_;
    while (!wake_.wait_until(lock, next, [this] { return done_; })) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      char line[200];
      std::snprintf(line, sizeof line, "%s: derive: %.1f s: %s\n", program_.c_str(), elapsed, stage_.c_str());
      std::cerr << line << std::flush;
      next += kEvery;
    }
  }

  const std::string program_;
  const std::chrono::steady_clock::time_point start_;
  const std::chrono::steady_clock::duration first_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::string stage_ = "starting";
  bool done_ = false;
  std::thread thread_;  // last: started once the members it reads exist
};

}  // namespace

std::string OutputDirectoryProblem(const std::string& dir) {
  namespace fs = std::filesystem;
  if (dir.empty()) return "the output directory is an empty path";
  std::error_code ec;
  fs::path existing = dir;
  if (fs::exists(existing, ec)) {
    if (!fs::is_directory(existing, ec)) return "'" + dir + "' exists and is not a directory";
  } else {
    existing = fs::absolute(existing, ec).parent_path();
    while (!fs::exists(existing, ec) && existing != existing.parent_path()) existing = existing.parent_path();
    if (!fs::is_directory(existing, ec)) {
      return "cannot create '" + dir + "': " + existing.string() + " is not a directory";
    }
  }
  std::string probe = (existing / ".locogen-write-test-XXXXXX").string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) {
    const std::string why = std::strerror(errno);
    return (existing == fs::path(dir) ? "cannot write into '" + dir + "'"
                                      : "cannot create '" + dir + "' in " + existing.string()) +
           ": " + why;
  }
  ::close(fd);
  ::unlink(probe.c_str());
  return "";
}

CLI::App* AddDeriveCommand(CLI::App& app, DeriveCommandArgs& args) {
  CLI::App* derive = app.add_subcommand("derive", "derive SPEC into C++ kernels and LaTeX in DIR");
  derive->add_option("spec", args.spec, "model spec (YAML)")->required();
  derive->add_option("--out", args.out, "output directory")->required();
  derive->add_option("--display-path", args.display_path,
                     "spec path printed in the generated files (default: SPEC as given)");
  derive
      ->add_option("--bracket-depth", args.bracket_depth,
                   "Lie bracket depth of the rank test, 1 or 2 (default 0: 2 for two shape variables, else 1)")
      ->check(CLI::Range(0, 2));
  derive->add_flag("--quiet", args.quiet, "no progress report on stderr for long derivations");
  derive
      ->add_option("--progress-after", args.progress_after,
                   "seconds before the first progress line on stderr (default 2; then every 2 s)")
      ->check(CLI::Range(0.0, 3600.0));
  return derive;
}

int RunDeriveCommand(const DeriveCommandArgs& args, const std::string& program) {
  if (const std::string problem = OutputDirectoryProblem(args.out); !problem.empty()) {
    std::cerr << program << ": error: --out: " << problem << "\n";
    return kExitBadInput;
  }
  try {
    DeriveOptions options;
    options.bracket_depth = args.bracket_depth;
    std::optional<ProgressReport> progress;
    if (!args.quiet) {
      progress.emplace(program, args.progress_after);
      options.progress = [&progress](const char* stage) { progress->Stage(stage); };
    }
    DerivedModel m = DeriveSpecFile(args.spec, options);
    DiskSink sink(args.out);
    EmitModel(m, args.display_path.empty() ? args.spec : args.display_path, sink);
    std::cout << Summary(m) << "  wrote " << m.spec->name << "_kernels{.h,-inl.h,.cpp,_float.cpp} and "
              << m.spec->name << ".tex to " << args.out << "\n";
    return 0;
  } catch (const SpecError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << program << ": internal error: " << e.what() << "\n";
    return kExitInternalError;
  }
}

}  // namespace locogen::gen
