#include "report/formulas.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <utility>

#include "report/process.h"
#include "report/text.h"

namespace locogen::cli::report {
namespace {

namespace fs = std::filesystem;

std::string Block(const std::string& document, const std::string& name) {
  const std::string begin = "% locogen-begin " + name + "\n", end = "% locogen-end " + name + "\n";
  const std::size_t a = document.find(begin);
  if (a == std::string::npos) return "";
  const std::size_t b = document.find(end, a);
  return b == std::string::npos ? "" : document.substr(a + begin.size(), b - a - begin.size());
}

void ReplaceAll(std::string* s, const std::string& from, const std::string& to) {
  for (std::size_t i = s->find(from); i != std::string::npos; i = s->find(from, i + to.size())) {
    s->replace(i, from.size(), to);
  }
}

// dvisvgm's SVG for inlining in HTML: no XML declaration, comment or namespace declarations
// (HTML knows svg and xlink:href; and the page mentions no URL), ids unique in the page.
std::string Inline(std::string svg, const std::string& prefix) {
  const std::size_t start = svg.find("<svg");
  svg = start == std::string::npos ? "" : svg.substr(start);
  ReplaceAll(&svg, " xmlns='http://www.w3.org/2000/svg'", "");
  ReplaceAll(&svg, " xmlns:xlink='http://www.w3.org/1999/xlink'", "");
  ReplaceAll(&svg, "id='", "id='" + prefix);
  ReplaceAll(&svg, "href='#", "href='#" + prefix);
  ReplaceAll(&svg, "<svg ", "<svg style='max-width: 100%; height: auto' ");
  return svg;
}

std::string Note(const std::string& text) { return "<p class=\"note\">" + Html(text) + "</p>\n"; }

}  // namespace

const std::vector<std::string>& FormulaBlocks() {
  static const std::vector<std::string> kBlocks = {"body-velocity-matrix", "local-connection", "constraint-determinant",
                                                   "singular-set",         "height-function",  "mass-matrix"};
  return kBlocks;
}

std::string FormulasHtml(const std::string& document, const std::vector<std::string>& names) {
  std::vector<std::pair<std::string, std::string>> blocks;
  for (const std::string& n : names) {
    if (std::string b = Block(document, n); !b.empty()) blocks.push_back({n, std::move(b)});
  }
  const std::size_t body = document.find("\\begin{document}");
  if (blocks.empty() || body == std::string::npos) return "";
  std::string html =
      "<h2>Formulas</h2>\n<p>From the model's LaTeX document (the same as the PDF), typeset by latex and "
      "dvisvgm:</p>\n";
  // One page per block, as wide as the document's text.
  std::string preamble = document.substr(0, body);
  ReplaceAll(&preamble, "\\usepackage[margin=1.5cm]{geometry}",
             "\\usepackage[paperwidth=18cm,paperheight=500cm,margin=0pt]{geometry}");
  std::string tex = preamble + "\\begin{document}\n\\pagestyle{empty}\\raggedright\n";
  for (std::size_t i = 0; i < blocks.size(); ++i) tex += (i ? "\\clearpage\n" : "") + blocks[i].second;
  tex += "\\end{document}\n";

  std::string dir_name = (fs::temp_directory_path() / "locogen-formulas-XXXXXX").string();
  if (::mkdtemp(dir_name.data()) == nullptr)
    return html + Note("The formulas could not be typeset: no temporary directory.");
  const fs::path dir(dir_name);
  std::ofstream(dir / "formulas.tex") << tex;
  // latex, then, if it succeeded, dvisvgm on its output (stdin /dev/null: neither waits for input).
  const std::string latex_log = (dir / "latex.out").string(), dvisvgm_log = (dir / "dvisvgm.out").string();
  JobResult rc = RunAll({Job{{"latex", "-interaction=nonstopmode", "-halt-on-error", "formulas.tex"}, latex_log}},
                        dir.string(), 1)[0];
  if (rc.found && rc.exit_code == 0) {
    rc = RunAll({Job{{"dvisvgm", "--no-fonts", "--exact-bbox", "--page=1-", "-o", "formula-%p.svg", "formulas.dvi"},
                     dvisvgm_log}},
                dir.string(), 1)[0];
  }
  if (!rc.found) {
    html += Note(
        "The formulas are in the PDF only: latex and dvisvgm are needed to show them here "
        "(apt-get install texlive-latex-base dvisvgm).");
  } else if (rc.exit_code != 0) {
    html += Note("The formulas could not be typeset: " + TexErrors(ReadText(latex_log) + ReadText(dvisvgm_log)));
  } else {
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      const std::string n = std::to_string(i + 1);
      html += "<figure class=\"formula\" id=\"formula-" + Html(blocks[i].first) + "\">\n" +
              Inline(ReadText(dir / ("formula-" + n + ".svg")), "f" + n + "-") + "\n</figure>\n";
    }
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  return html;
}

}  // namespace locogen::cli::report
