#include "locogen/core/output_sink.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace locogen::gen {

void DiskSink::Write(const std::string& relative_path, const std::string& contents) {
  const std::filesystem::path path = std::filesystem::path(root_) / relative_path;
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  if (ec) throw std::runtime_error("cannot create directory " + path.parent_path().string());
  {
    std::ifstream in(path, std::ios::binary);
    if (in) {
      std::ostringstream old;
      old << in.rdbuf();
      if (old.str() == contents) return;
    }
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << contents;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace locogen::gen
