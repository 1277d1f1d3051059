// The CLI's contract run in process: each case of the data files given on the command line
// (tests/cli/contract.yaml, tests/optimize/contract.yaml; their format is described at the top of
// tests/cli/contract.yaml) is one test that calls locogen::cli::Main, as the `locogen` executable
// does, in a fresh work directory, from the source directory, with stdout and stderr captured,
// and checks the exit code, the output and the files. One process runs many cases: a process per
// case cost about 0.6 s under the sanitizers (their exit-time leak check with GiNaC loaded).
#include <regex.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "cli_main.h"

namespace fs = std::filesystem;

namespace {

// What each user file holds before the command runs (unchanged / changed are checked against it).
constexpr const char* kUserText = "a file of the user's\n";

// A POSIX extended regular expression, searched for anywhere in the text: '.' matches any
// character, newlines too, and '^' and '$' match at the text's ends only (CMake's semantics, in
// which the contract was first written).
class Regex {
 public:
  explicit Regex(const std::string& pattern) {
    const int rc = regcomp(&re_, pattern.c_str(), REG_EXTENDED | REG_NOSUB);
    if (rc != 0) {
      char buf[256];
      regerror(rc, &re_, buf, sizeof buf);
      throw std::runtime_error("bad regex '" + pattern + "': " + buf);
    }
  }
  ~Regex() { regfree(&re_); }
  Regex(const Regex&) = delete;
  Regex& operator=(const Regex&) = delete;
  bool Search(const std::string& text) const { return regexec(&re_, text.c_str(), 0, nullptr, 0) == 0; }

 private:
  regex_t re_{};
};

struct Case {
  std::string where;  // file:line, for messages
  std::string name;
  std::vector<std::string> run, before;
  int exit = 0;
  std::optional<std::string> stdout_re, stderr_re, not_stdout_re;
  std::vector<std::string> user_files, exists, absent, unchanged, changed, exists_with_pdflatex;
  std::optional<std::pair<std::string, std::string>> file_matches;  // file, regex
};

struct Output {
  int code = -1;
  std::string out, err;
};

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// The command line as a shell would take it, <WORK> replaced.
std::string Quoted(const std::vector<std::string>& args, const std::string& work) {
  std::string s = "locogen";
  for (const std::string& a : args) s += " '" + Replace(a, "<WORK>", work) + "'";
  return s;
}

// locogen ARGS in process, stdout and stderr captured; the streams' formatting reset afterwards
// (a command that changes std::cout's precision must not change the next case's output).
Output Run(const std::vector<std::string>& args, const std::string& work) {
  std::vector<std::string> argv_text{"locogen"};
  for (const std::string& a : args) argv_text.push_back(Replace(a, "<WORK>", work));
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  Output o;
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  o.code = locogen::cli::Main(static_cast<int>(argv_text.size()), argv.data());
  std::cout.flush();
  std::cerr.flush();
  o.out = testing::internal::GetCapturedStdout();
  o.err = testing::internal::GetCapturedStderr();
  for (std::ostream* s : {&std::cout, &std::cerr}) {
    std::ostream* const tie = s->tie();  // (copyfmt copies the tie too: cerr stays tied to cout)
    s->clear();
    s->copyfmt(std::ios(nullptr));
    s->tie(tie);
  }
  return o;
}

std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void Check(const Case& c, const std::string& work) {
  fs::remove_all(work);
  fs::create_directories(work);
  for (const std::string& f : c.user_files) {
    fs::create_directories((fs::path(work) / f).parent_path());
    std::ofstream(fs::path(work) / f) << kUserText;
  }
  if (!c.before.empty()) {
    const Output b = Run(c.before, work);
    ASSERT_EQ(b.code, 0) << "before: " << Quoted(c.before, work) << "\nstderr: " << b.err;
  }
  const Output o = Run(c.run, work);
  const std::string context = "\n" + c.where + ": " + Quoted(c.run, work) + "\nexit: " + std::to_string(o.code) +
                              "\nstdout: " + o.out + "\nstderr: " + o.err;
  EXPECT_EQ(o.code, c.exit) << "exit code" << context;
  // An exception the commands do not handle, or a sanitizer's report.
  EXPECT_FALSE(Regex("internal error|ERROR: [A-Za-z]+Sanitizer|runtime error: ").Search(o.err))
      << "the command crashed" << context;
  if (c.stdout_re) {
    EXPECT_TRUE(Regex(*c.stdout_re).Search(o.out)) << "stdout does not match '" << *c.stdout_re << "'" << context;
  }
  if (c.not_stdout_re) {
    EXPECT_FALSE(Regex(*c.not_stdout_re).Search(o.out)) << "stdout matches '" << *c.not_stdout_re << "'" << context;
  }
  if (c.stderr_re) {
    EXPECT_TRUE(Regex(*c.stderr_re).Search(o.err)) << "stderr does not match '" << *c.stderr_re << "'" << context;
  }
  const auto text = [&](const std::string& f) {
    const fs::path p = fs::path(work) / f;
    return fs::is_regular_file(p) ? ReadFile(p) : std::string();
  };
  for (const std::string& f : c.exists) EXPECT_NE(text(f), "") << f << " is missing or empty" << context;
  if (std::string(LOCOGEN_PDFLATEX) != "") {
    for (const std::string& f : c.exists_with_pdflatex)
      EXPECT_NE(text(f), "") << f << " is missing or empty" << context;
  }
  for (const std::string& f : c.absent) EXPECT_FALSE(fs::exists(fs::path(work) / f)) << f << " exists" << context;
  for (const std::string& f : c.unchanged)
    EXPECT_EQ(text(f), kUserText) << f << " was overwritten or removed" << context;
  for (const std::string& f : c.changed)
    EXPECT_NE(text(f), kUserText) << f << " still holds the user's text" << context;
  if (c.file_matches) {
    EXPECT_TRUE(Regex(c.file_matches->second).Search(text(c.file_matches->first)))
        << c.file_matches->first << " does not match '" << c.file_matches->second << "'" << context;
  }
}

// ---- the data files ----------------------------------------------------------------------------

struct FileError : std::runtime_error {
  FileError(const std::string& file, const YAML::Node& n, const std::string& what)
      : std::runtime_error(file + ":" + std::to_string(n.Mark().line + 1) + ": error: " + what) {}
};

std::vector<std::string> Strings(const std::string& file, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence()) throw FileError(file, n, "'" + key + "' must be a list");
  std::vector<std::string> out;
  for (const YAML::Node& x : n) {
    if (!x.IsScalar()) throw FileError(file, x, "'" + key + "' holds a value that is not a string");
    out.push_back(x.Scalar());
  }
  return out;
}

// The cases of one entry: a case, or a corpus (every FILE in DIR matching *.EXT, whose first line
// '# expect: REGEX' is the stderr it must produce, each run with <FILE> in `run` replaced by it).
std::vector<Case> Parse(const std::string& file, const YAML::Node& e) {
  if (!e.IsMap()) throw FileError(file, e, "each entry must be a map");
  static const std::set<std::string> keys{"name",      "run",        "before",       "exit",   "stdout",
                                          "stderr",    "not_stdout", "user_files",   "exists", "absent",
                                          "unchanged", "changed",    "file_matches", "corpus", "exists_with_pdflatex"};
  for (const auto& kv : e) {
    if (!keys.count(kv.first.Scalar())) throw FileError(file, kv.first, "unknown key '" + kv.first.Scalar() + "'");
  }
  for (const char* k : {"name", "run", "exit"}) {
    if (!e[k]) throw FileError(file, e, std::string("an entry needs '") + k + "'");
  }
  Case c;
  c.where = file + ":" + std::to_string(e.Mark().line + 1);
  c.name = e["name"].Scalar();
  c.run = Strings(file, e["run"], "run");
  c.exit = e["exit"].as<int>();
  if (e["before"]) c.before = Strings(file, e["before"], "before");
  const auto opt = [&](const char* k, std::optional<std::string>& out) {
    if (e[k]) out = e[k].Scalar();
  };
  opt("stdout", c.stdout_re);
  opt("stderr", c.stderr_re);
  opt("not_stdout", c.not_stdout_re);
  const std::pair<const char*, std::vector<std::string>*> lists[] = {
      {"user_files", &c.user_files}, {"exists", &c.exists},   {"absent", &c.absent},
      {"unchanged", &c.unchanged},   {"changed", &c.changed}, {"exists_with_pdflatex", &c.exists_with_pdflatex}};
  for (const auto& [k, out] : lists) {
    if (e[k]) *out = Strings(file, e[k], k);
  }
  if (const YAML::Node m = e["file_matches"]) {
    if (!m.IsMap() || !m["file"] || !m["regex"]) throw FileError(file, m, "'file_matches' needs 'file' and 'regex'");
    c.file_matches = {{m["file"].Scalar(), m["regex"].Scalar()}};
  }
  if (!e["corpus"]) return {c};
  // corpus: DIR/*.EXT
  const std::string pattern = e["corpus"].Scalar();
  const std::size_t star = pattern.find("/*.");
  if (star == std::string::npos || c.stderr_re) throw FileError(file, e, "'corpus' is DIR/*.EXT, without 'stderr'");
  const std::string dir = pattern.substr(0, star), ext = pattern.substr(star + 2);
  std::vector<fs::path> files;
  for (const auto& f : fs::directory_iterator(dir)) {
    if (f.path().extension() == ext) files.push_back(f.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw FileError(file, e, "the corpus " + pattern + " is empty");
  std::vector<Case> out;
  for (const fs::path& f : files) {
    std::ifstream in(f);
    std::string first;
    std::getline(in, first);
    const std::string tag = "# expect: ";
    if (first.rfind(tag, 0) != 0) throw FileError(file, e, f.string() + " does not start with '" + tag + "REGEX'");
    Case one = c;
    one.name = c.name + "." + f.stem().string();
    one.stderr_re = first.substr(tag.size());
    for (std::string& a : one.run) a = Replace(a, "<FILE>", f.string());
    out.push_back(one);
  }
  return out;
}

class ContractTest : public testing::Test {
 public:
  ContractTest(Case c, std::string work) : c_(std::move(c)), work_(std::move(work)) {}
  void TestBody() override { Check(c_, work_); }

 private:
  Case c_;
  std::string work_;
};

}  // namespace

// contract_test FILE.yaml... [gtest options]: run from the source directory (paths in the cases
// are relative to it).
int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) files.push_back(fs::absolute(argv[i]).string());
  fs::current_path(LOCOGEN_SOURCE_DIR);
  std::set<std::string> names;
  try {
    for (const std::string& file : files) {
      const YAML::Node doc = YAML::LoadFile(file);
      if (!doc.IsSequence()) throw FileError(file, doc, "the contract is a list of cases");
      const std::string suite = fs::path(file).parent_path().filename().string();  // cli, optimize
      for (const YAML::Node& e : doc) {
        for (Case& c : Parse(file, e)) {
          std::string id = c.name;
          for (char& ch : id) {
            if (ch == '.' || ch == '-') ch = '_';
          }
          if (!names.insert(suite + "." + id).second)
            throw FileError(file, e, "the case '" + c.name + "' is there twice");
          const std::string work = std::string(LOCOGEN_CONTRACT_WORK) + "/" + suite + "/" + c.name;
          testing::RegisterTest(("Contract_" + suite).c_str(), id.c_str(), nullptr, nullptr, __FILE__, __LINE__,
                                [c = std::move(c), work]() -> testing::Test* { return new ContractTest(c, work); });
        }
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "contract_test: " << e.what() << "\n";
    return 2;
  }
  if (names.empty()) {
    std::cerr << "contract_test: no cases (give the contract files)\n";
    return 2;
  }
  return RUN_ALL_TESTS();
}
