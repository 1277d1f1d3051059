// The report's output directory (cli/src/report/out_dir.h): a report removes only the
// files its manifest says an earlier report wrote, refuses to overwrite files of the user's unless
// forced, and records what it wrote.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "report/out_dir.h"
#include "report_test_support.h"

namespace locogen::cli {
namespace {

using namespace test_support;  // NOLINT(google-build-using-namespace): the tests' helpers

constexpr const char* kUsers = "a file of the user's\n";

void Put(const fs::path& path, const std::string& text = kUsers) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

/// A directory holding a previous report's manifest listing `previous` (those files exist too).
fs::path WithManifest(const std::string& tag, const std::vector<std::string>& previous) {
  const fs::path dir = TestDir(tag);
  std::string manifest = "# locogen report: the files the report wrote\n";
  for (const std::string& name : previous) {
    Put(dir / name, "old report\n");
    manifest += name + "\n";
  }
  Put(dir / report::kManifest, manifest);
  return dir;
}

TEST(ReportOutDirTest, ClaimRemovesThePreviousReportsFilesAndNothingElse) {
  const fs::path dir = WithManifest("claim", {"trajectory.png", "connection_x.dat"});
  Put(dir / "notes.txt");
  report::OutDir out(dir.string());
  out.Claim({"connection_x.dat", "index.html"}, /*force=*/false);
  EXPECT_FALSE(fs::exists(dir / "trajectory.png")) << "a stale file of the previous report is left";
  EXPECT_FALSE(fs::exists(dir / "connection_x.dat"));
  EXPECT_FALSE(fs::exists(dir / report::kManifest));
  EXPECT_EQ(ReadFile(dir / "notes.txt"), kUsers);
  out.Write("index.html", "<html>\n");
  out.SaveManifest();
  EXPECT_EQ(ManifestOf(dir), std::set<std::string>{"index.html"});
  EXPECT_EQ(out.files(), std::vector<std::string>{"index.html"});
  fs::remove_all(dir);
}

TEST(ReportOutDirTest, FilesOfTheUsersWithAnOutputsNameAreNamedAndKept) {
  const fs::path dir = TestDir("users");
  Put(dir / "index.html");
  Put(dir / "summary.json");
  report::OutDir out(dir.string());
  try {
    out.Claim({"index.html", "summary.json", "gait.dat"}, /*force=*/false);
    ADD_FAILURE() << "Claim did not refuse";
  } catch (const report::OutDirError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("holds 2 files that this report would overwrite"), std::string::npos) << what;
    EXPECT_NE(what.find("index.html, summary.json"), std::string::npos) << what;
    EXPECT_NE(what.find("--force"), std::string::npos) << what;
  }
  EXPECT_EQ(ReadFile(dir / "index.html"), kUsers);
  EXPECT_EQ(ReadFile(dir / "summary.json"), kUsers);
  EXPECT_FALSE(fs::exists(dir / report::kManifest));
  fs::remove_all(dir);
}

TEST(ReportOutDirTest, ForceOverwritesThem) {
  const fs::path dir = TestDir("force");
  Put(dir / "index.html");
  report::OutDir out(dir.string());
  out.Claim({"index.html"}, /*force=*/true);
  out.Write("index.html", "<html>\n");
  EXPECT_EQ(ReadFile(dir / "index.html"), "<html>\n");
  fs::remove_all(dir);
}

TEST(ReportOutDirTest, ADirectoryWithAnOutputsNameIsAnErrorAlsoWhenForced) {
  const fs::path dir = TestDir("subdir");
  Put(dir / "index.html" / "keep");
  report::OutDir out(dir.string());
  for (const bool force : {false, true}) {
    try {
      out.Claim({"index.html"}, force);
      ADD_FAILURE() << "Claim did not refuse (force " << force << ")";
    } catch (const report::OutDirError& e) {
      EXPECT_NE(std::string(e.what()).find("holds a directory index.html"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(ReadFile(dir / "index.html" / "keep"), kUsers);
  fs::remove_all(dir);
}

TEST(ReportOutDirTest, AManifestCannotReachOutsideTheDirectory) {
  const fs::path dir = WithManifest("outside", {});
  const fs::path outside = dir.string() + "_outside.txt";
  Put(outside);
  Put(dir / "sub" / "x.png");
  fs::create_symlink(outside, dir / "link.png");
  Put(dir / report::kManifest,
      "../" + outside.filename().string() + "\nsub/x.png\n..\n.\nlink.png\n" + outside.string() + "\n");
  report::OutDir out(dir.string());
  out.Claim({"index.html"}, /*force=*/false);
  EXPECT_EQ(ReadFile(outside), kUsers);
  EXPECT_EQ(ReadFile(dir / "sub" / "x.png"), kUsers);
  EXPECT_FALSE(fs::exists(fs::symlink_status(dir / "link.png")))
      << "the link the manifest lists is removed (not its target)";
  fs::remove_all(dir);
  fs::remove(outside);
}

TEST(ReportOutDirTest, AFileInTheWayOfTheDirectoryIsAnError) {
  const fs::path dir = TestDir("file");
  Put(dir);
  report::OutDir out(dir.string());
  EXPECT_THROW(out.Claim({"index.html"}, false), report::OutDirError);
  EXPECT_EQ(ReadFile(dir), kUsers);
  fs::remove(dir);
  EXPECT_THROW(report::OutDir(""), report::OutDirError);
}

}  // namespace
}  // namespace locogen::cli
