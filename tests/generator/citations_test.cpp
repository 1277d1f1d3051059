// The tests that the LaTeX document's paper appendix (generator/src/emit/latex/paper_appendix.cpp) and
// docs/paper-differences.md cite as evidence exist: every "SuiteTest.Name" there (a parameterised
// instance "/param" stripped) is defined by a TEST, TEST_F or TEST_P in tests/. A renamed test
// left the document citing one that no longer existed (issue 18).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>

#include "stage_support.h"

namespace locogen::gen {
namespace {

namespace fs = std::filesystem;
using stage_test::SourcePath;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(CitationsTest, EveryCitedTestExists) {
  std::set<std::string> defined;  // "Suite.Name"
  const std::regex test_macro(R"(TEST(?:_F|_P)?\(\s*(\w+),\s*(\w+)\))");
  for (const auto& e : fs::recursive_directory_iterator(SourcePath("tests"))) {
    if (e.path().extension() != ".cpp") continue;
    const std::string text = Read(e.path());
    for (std::sregex_iterator m(text.begin(), text.end(), test_macro), end; m != end; ++m) {
      defined.insert((*m)[1].str() + "." + (*m)[2].str());
      defined.insert((*m)[1].str());  // a whole suite may be cited
    }
  }
  ASSERT_GT(defined.size(), 100u);
  const std::regex citation(R"(\b([A-Z]\w*Test)(?:\.(\w+))?\b)");
  int cited = 0;
  for (const char* file : {"generator/src/emit/latex/paper_appendix.cpp", "docs/paper-differences.md"}) {
    const std::string text = Read(SourcePath(file));
    for (std::sregex_iterator m(text.begin(), text.end(), citation), end; m != end; ++m) {
      const std::string name = (*m)[2].matched ? (*m)[1].str() + "." + (*m)[2].str() : (*m)[1].str();
      EXPECT_TRUE(defined.count(name)) << file << " cites " << name << ", which no test defines";
      ++cited;
    }
  }
  EXPECT_GE(cited, 10);
}

}  // namespace
}  // namespace locogen::gen
