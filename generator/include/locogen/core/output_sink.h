// Where emitters write (protobuf's GeneratorContext style). Stages never touch files.
#pragma once

#include <map>
#include <string>

namespace locogen::gen {

class OutputSink {
 public:
  virtual ~OutputSink() = default;
  /// Writes `contents` to `relative_path` (relative to the sink's root).
  virtual void Write(const std::string& relative_path, const std::string& contents) = 0;
};

/// Writes files under a directory, creating it; a file whose contents are unchanged is not
/// rewritten (TableGen's --write-if-changed), so builds do not cascade. Throws std::runtime_error
/// on I/O failure.
class DiskSink : public OutputSink {
 public:
  explicit DiskSink(std::string root) : root_(std::move(root)) {}
  void Write(const std::string& relative_path, const std::string& contents) override;

 private:
  std::string root_;
};

/// Keeps files in memory (tests, --spec evaluation).
class MemorySink : public OutputSink {
 public:
  void Write(const std::string& relative_path, const std::string& contents) override {
    files[relative_path] = contents;
  }
  std::map<std::string, std::string> files;
};

}  // namespace locogen::gen
