#include "layout.h"

#include <algorithm>

namespace locogen::gen::latex {

void Align::Add(const std::string& lhs, const FormPtr& rhs) {
  // Continuation lines start at the equals sign plus a quad.
  const double width = kDisplayWidth / scale_ - TexWidth(lhs) - 30;
  const std::vector<std::string> parts = Break(rhs, std::max(width, 200.0));
  std::string s = "  " + lhs + " &= " + parts[0];
  for (std::size_t i = 1; i < parts.size(); ++i) s += " \\\\\n  &\\quad " + parts[i];
  lines_.push_back(s);
}

void Align::AddTex(const std::string& lhs, const std::string& rhs) { lines_.push_back("  " + lhs + " &= " + rhs); }

std::string Align::Tex() const {
  std::string s = "\\begin{align*}\n";
  for (std::size_t i = 0; i < lines_.size(); ++i) s += lines_[i] + (i + 1 < lines_.size() ? " \\\\\n" : "\n");
  return s + "\\end{align*}\n";
}

std::string EntryIndex(int rows, int cols, int i, int j) {
  if (rows == 1 && cols == 1) return "";
  if (cols == 1) return "_{" + std::to_string(i) + "}";
  if (rows == 1) return "_{" + std::to_string(j) + "}";
  if (rows > 9 || cols > 9) return "_{" + std::to_string(i) + "," + std::to_string(j) + "}";
  return "_{" + std::to_string(i) + std::to_string(j) + "}";
}

std::string MatrixDisplay(const std::string& lhs, const std::string& prefix, const std::vector<FormPtr>& entries,
                          int rows, int cols, double scale) {
  std::vector<double> col(static_cast<std::size_t>(cols), 0);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      const double w = Width(entries[static_cast<std::size_t>(i * cols + j)]);
      col[static_cast<std::size_t>(j)] = std::max(col[static_cast<std::size_t>(j)], w);
    }
  }
  double total = TexWidth(lhs) + 14 + TexWidth(prefix) + 12;  // "=", brackets
  for (double w : col) total += w + 10;                       // \arraycolsep on both sides
  if (total > kDisplayWidth / scale) return "";
  std::string s = "\\[ " + lhs + " = " + prefix + (prefix.empty() ? "" : " ") + "\\begin{bmatrix} ";
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) s += (j ? " & " : "") + Tex(entries[static_cast<std::size_t>(i * cols + j)]);
    s += i + 1 < rows ? " \\\\ " : " ";
  }
  return s + "\\end{bmatrix} \\]\n";
}

bool Symmetric(const std::vector<FormPtr>& entries, int rows, int cols) {
  if (rows != cols || rows < 2) return false;
  for (int i = 0; i < rows; ++i) {
    for (int j = i + 1; j < cols; ++j) {
      if (Twin(entries[static_cast<std::size_t>(i * cols + j)]) !=
          Twin(entries[static_cast<std::size_t>(j * cols + i)])) {
        return false;
      }
    }
  }
  return true;
}

EntryName Indexed(const std::string& name, int rows, int cols) {
  return [name, rows, cols](int i, int j) { return name + EntryIndex(rows, cols, i, j); };
}

std::string EntryList(const EntryName& lhs, const std::vector<FormPtr>& entries, int rows, int cols,
                      const std::function<FormPtr(const FormPtr&)>& rhs, double scale) {
  const bool symmetric = Symmetric(entries, rows, cols);
  Align a(scale);
  int zeros = 0;
  for (int i = 0; i < rows; ++i) {
    for (int j = symmetric ? i : 0; j < cols; ++j) {
      const FormPtr& e = entries[static_cast<std::size_t>(i * cols + j)];
      if (IsZero(e)) {
        ++zeros;
        continue;
      }
      a.Add(lhs(i + 1, j + 1), rhs ? rhs(e) : e);
    }
  }
  std::string s;
  if (!a.empty()) s += a.Tex();
  if (symmetric) {
    s += std::string("(symmetric: only $i \\le j$ shown") + (zeros ? "; the other entries are 0" : "") + ")\n\n";
  } else if (zeros && !a.empty()) {
    s += "(the other entries are 0)\n\n";
  } else if (a.empty()) {
    s += "(all entries are 0)\n\n";
  }
  return s;
}

}  // namespace locogen::gen::latex
