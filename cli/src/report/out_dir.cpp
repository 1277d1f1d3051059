#include "report/out_dir.h"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include "report/text.h"

namespace locogen::cli::report {

namespace fs = std::filesystem;

namespace {

/// The plain file names (no directory part) the manifest in `dir` lists.
std::set<std::string> ReadManifest(const fs::path& dir) {
  std::set<std::string> names;
  std::istringstream in(ReadText(dir / kManifest));
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#' || line == "." || line == ".." || line == kManifest) continue;
    if (line.find('/') != std::string::npos || line.find('\0') != std::string::npos) continue;
    names.insert(line);
  }
  return names;
}

}  // namespace

OutDir::OutDir(const std::string& dir) : dir_(dir) {
  if (dir.empty()) throw OutDirError("report: no output directory given");
  std::error_code ec;
  dir_ = fs::absolute(dir_, ec);
  if (ec) throw OutDirError("report: cannot resolve " + dir + ": " + ec.message());
}

void OutDir::Claim(const std::vector<std::string>& planned, bool force) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) {
    throw OutDirError("report: cannot create output directory " + dir_.string() + ": " +
                      (ec ? ec.message() : std::string("not a directory")));
  }
  planned_ = planned;
  const std::set<std::string> previous = ReadManifest(dir_);
  std::vector<std::string> theirs;
  for (const std::string& name : planned_) {
    if (fs::is_directory(fs::symlink_status(Path(name), ec))) {
      throw OutDirError("--out " + dir_.string() + " holds a directory " + name +
                        " where the report writes a file of that name; choose another directory");
    }
    if (!previous.count(name) && fs::exists(fs::symlink_status(Path(name), ec))) theirs.push_back(name);
  }
  if (!theirs.empty() && !force) {
    std::string list;
    for (std::size_t k = 0; k < theirs.size() && k < 8; ++k) list += (k ? ", " : "") + theirs[k];
    if (theirs.size() > 8) list += " (and " + std::to_string(theirs.size() - 8) + " more)";
    throw OutDirError("--out " + dir_.string() + " holds " + std::to_string(theirs.size()) + " file" +
                      (theirs.size() == 1 ? "" : "s") +
                      " that this report would overwrite and that no earlier report " + "wrote: " + list +
                      "; choose another directory, or pass --force to overwrite them");
  }
  for (const std::string& name : previous) {
    const fs::path p = Path(name);
    if (fs::is_regular_file(fs::symlink_status(p, ec)) || fs::is_symlink(fs::symlink_status(p, ec))) fs::remove(p, ec);
  }
  fs::remove(Path(kManifest), ec);
}

void OutDir::SaveManifest() const {
  std::string text =
      "# locogen report: the files the report wrote into this directory; the next report here "
      "removes them first\n";
  std::error_code ec;
  for (const std::string& name : planned_) {
    if (fs::exists(fs::symlink_status(Path(name), ec))) text += name + "\n";
  }
  std::ofstream f(Path(kManifest), std::ios::binary | std::ios::trunc);
  f << text;
}

void OutDir::Write(const std::string& name, const std::string& content) {
  Add(name);
  std::ofstream f(Path(name), std::ios::binary | std::ios::trunc);
  f << content;
  f.close();
  if (!f) throw OutDirError("report: cannot write " + Path(name).string());
}

void OutDir::AddProduced(const std::string& name, const std::string& tool) {
  std::error_code ec;
  if (!fs::is_regular_file(Path(name), ec) || fs::file_size(Path(name), ec) == 0) {
    throw std::runtime_error("report: " + tool + " did not produce " + Path(name).string());
  }
  Add(name);
}

void OutDir::Add(const std::string& name) {
  // Every name must be planned: the manifest, and the check for the user's files, rely on it.
  if (std::find(planned_.begin(), planned_.end(), name) == planned_.end()) {
    throw std::logic_error("report: " + name + " is not among the planned files");
  }
  if (std::find(files_.begin(), files_.end(), name) == files_.end()) files_.push_back(name);
}

}  // namespace locogen::cli::report
