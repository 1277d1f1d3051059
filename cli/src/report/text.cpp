#include "report/text.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace locogen::cli::report {

std::string GpString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') {
      out += '\'';
    } else if (c == '\\') {
      out += '/';
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string Html(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string FileStem(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    out += ok ? c : '_';
  }
  return out.empty() ? std::string("model") : out;
}

std::string Short(double v, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string FirstLines(const std::string& text, int max_lines) {
  std::istringstream in(text);
  std::string line, out;
  int n = 0;
  while (n < max_lines && std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    out += (n ? "\n" : "") + line;
    ++n;
  }
  return out;
}

std::string TexErrors(const std::string& log) {
  std::istringstream in(log);
  std::string line, errors;
  int keep = 0;
  while (std::getline(in, line)) {
    if (!line.empty() && (line[0] == '!' || line.find("ERROR") != std::string::npos)) keep = 4;
    if (keep > 0) {
      errors += line + "\n";
      --keep;
    }
  }
  return FirstLines(errors.empty() ? log : errors, 8);
}

}  // namespace locogen::cli::report
