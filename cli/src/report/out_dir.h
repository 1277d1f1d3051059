// The report's output directory: writes files into it and keeps the list of files written, in the
// order they were first written (the list WriteReport returns).
//
// A report owns exactly the files its manifest (kManifest in the directory) lists: the files the
// previous report wrote there. Claim() removes those (so nothing of an earlier report is left
// stale, e.g. trajectory.png of a report with a gait), and refuses to start when a file of the
// user's, one not in the manifest, has the name of a file this report may write (unless forced).
// SaveManifest() records what this report wrote. Every other file in the directory is left alone.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace locogen::cli::report {

/// The manifest's file name.
constexpr const char* kManifest = ".locogen-report";

/// A problem with the output directory that is the user's to fix (exit 2): it cannot be created
/// or written, or it holds files of the user's that the report would overwrite (or a directory
/// where the report writes a file).
struct OutDirError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class OutDir {
 public:
  /// The directory `dir` (made absolute; nothing is created yet). Throws OutDirError if empty.
  explicit OutDir(const std::string& dir);

  /// Creates the directory, removes the files of the previous report (its manifest) and checks
  /// that no other file has a name in `planned` (every file the report may write, tools' output
  /// included); with `force` such files are overwritten. Throws OutDirError naming them, and for a
  /// directory with a planned name (also with `force`).
  void Claim(const std::vector<std::string>& planned, bool force);

  /// Writes the manifest: every planned file now in the directory (what this report wrote, also
  /// after a failure, so that the next report removes it).
  void SaveManifest() const;

  /// The absolute path of `name` in the directory.
  std::filesystem::path Path(const std::string& name) const { return dir_ / name; }
  /// The directory, absolute (so that paths stay valid in the tools' working directory).
  const std::filesystem::path& dir() const { return dir_; }

  /// Writes `content` to `name` (replacing it) and records it; OutDirError if it cannot. `name`
  /// must be planned.
  void Write(const std::string& name, const std::string& content);

  /// Records a file a tool wrote; throws if it is missing or empty.
  void AddProduced(const std::string& name, const std::string& tool);

  const std::vector<std::string>& files() const { return files_; }

 private:
  void Add(const std::string& name);

  std::filesystem::path dir_;
  std::vector<std::string> planned_;
  std::vector<std::string> files_;
};

}  // namespace locogen::cli::report
