// Text helpers of the report: escaping for gnuplot strings and HTML, file-name stems, readable
// numbers, and reading back the logs the tools write.
#pragma once

#include <filesystem>
#include <string>

namespace locogen::cli::report {

/// A gnuplot double-quoted string (no escapes are interpreted in what we put there).
std::string GpString(const std::string& s);

/// `s` with &, <, > and " escaped for HTML text and attribute values.
std::string Html(const std::string& s);

/// A file-name-safe version of the model name.
std::string FileStem(const std::string& name);

/// A readable number for scripts, labels and captions ("%.*g" with `digits` significant digits).
std::string Short(double v, int digits = 6);

/// The whole file (empty if it cannot be read).
std::string ReadText(const std::filesystem::path& path);

/// The first `max_lines` non-empty lines of `text`.
std::string FirstLines(const std::string& text, int max_lines);

/// What went wrong, from the log of latex, pdflatex or dvisvgm: each line that starts with "!"
/// (TeX's errors) or contains "ERROR" (dvisvgm's) with the three lines after it, else the log's
/// first lines; at most 8 non-empty lines.
std::string TexErrors(const std::string& log);

}  // namespace locogen::cli::report
