// Result files are written beside their name and renamed onto it: nothing planted at a predictable
// temporary name is followed, a link at the final name is replaced rather than written through, a
// file that is not published leaves nothing behind, and failures name the file and the reason.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "trady/automata/atomic_file.hpp"

namespace trady {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("trady_atomic_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

int hidden_files(const fs::path& dir) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(dir)) n += entry.path().filename().string().front() == '.';
  return n;
}

TEST(AtomicFile, WritesTheWholeFileAndLeavesNoTemporary) {
  const fs::path dir = scratch("whole");
  write_file_atomically(dir / "sub" / "summary.json", "{\"ok\": true}\n");
  EXPECT_EQ(read(dir / "sub" / "summary.json"), "{\"ok\": true}\n");
  EXPECT_EQ(hidden_files(dir / "sub"), 0);
  EXPECT_EQ(fs::status(dir / "sub" / "summary.json").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
  fs::remove_all(dir);
}

TEST(AtomicFile, ALinkPlantedAtTheOldTemporaryNameIsNotFollowed) {
  const fs::path dir = scratch("planted");
  const fs::path victim = dir / "victim.txt";
  std::ofstream(victim) << "keep me\n";
  fs::create_symlink(victim, dir / ".summary.json.tmp");
  write_file_atomically(dir / "summary.json", "new\n");
  EXPECT_EQ(read(victim), "keep me\n");
  EXPECT_EQ(read(dir / "summary.json"), "new\n");
  fs::remove_all(dir);
}

TEST(AtomicFile, ALinkAtTheFinalNameIsReplacedNotWrittenThrough) {
  const fs::path dir = scratch("final_link");
  const fs::path victim = dir / "victim.txt";
  std::ofstream(victim) << "keep me\n";
  fs::create_symlink(victim, dir / "events.csv");
  write_file_atomically(dir / "events.csv", "time_s\n");
  EXPECT_EQ(read(victim), "keep me\n");
  EXPECT_FALSE(fs::is_symlink(dir / "events.csv"));
  EXPECT_EQ(read(dir / "events.csv"), "time_s\n");
  fs::remove_all(dir);
}

TEST(AtomicFile, AFileNotPublishedLeavesTheOldOneAndNoTemporary) {
  const fs::path dir = scratch("unpublished");
  write_file_atomically(dir / "report.md", "old\n");
  {
    AtomicFile f(dir / "report.md");
    f.stream() << "half of a new report";
    f.write();
    EXPECT_TRUE(fs::exists(f.temporary()));
  }  // destroyed without publish(): an interrupted or failed run
  EXPECT_EQ(read(dir / "report.md"), "old\n");
  EXPECT_EQ(hidden_files(dir), 0);
  fs::remove_all(dir);
}

TEST(AtomicFile, FailuresNameTheFileAndTheReason) {
  const fs::path dir = scratch("failures");
  std::ofstream(dir / "a_file") << "x";
  try {
    write_file_atomically(dir / "a_file" / "inside.csv", "x");
    FAIL() << "a file cannot be a directory";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot write"), std::string::npos) << what;
    EXPECT_NE(what.find("inside.csv"), std::string::npos) << what;
  }
  fs::create_directories(dir / "a_directory");
  EXPECT_THROW(write_file_atomically(dir / "a_directory", "x"), std::runtime_error);  // rename onto a directory
  EXPECT_EQ(hidden_files(dir), 0);
  fs::remove_all(dir);
}

// --- StagedDirectory: a result directory replaced as a whole ---

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(StagedDirectory, ACommittedRunReplacesThePreviousSetAsAWhole) {
  const fs::path dir = scratch("staged_replace");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  std::ofstream(out / "events.csv") << "old events\n";
  std::ofstream(out / "plots.gp") << "old plots\n";
  {
    StagedDirectory staged(out);
    write_file_atomically(staged.path() / "events.csv", "new events\n");
    EXPECT_EQ(read(out / "events.csv"), "old events\n");  // untouched until commit
    staged.commit();
  }
  EXPECT_EQ(entries(out), (std::vector<std::string>{"events.csv"}));  // the old plots are gone
  EXPECT_EQ(read(out / "events.csv"), "new events\n");
  EXPECT_EQ(entries(dir), (std::vector<std::string>{".out.lock", "out"}));
  fs::remove_all(dir);
}

TEST(StagedDirectory, ASecondWriterIsRefusedWhileTheFirstRuns) {
  const fs::path dir = scratch("staged_lock");
  StagedDirectory first(dir / "out");
  try {
    StagedDirectory second(dir / "out");
    FAIL() << "two writers of one directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("another trady is writing it"), std::string::npos) << e.what();
  }
  first.commit();
  StagedDirectory third(dir / "out");  // free again once the first is done
  third.commit();
  fs::remove_all(dir);
}

TEST(StagedDirectory, AnUnfinishedRunLeavesTheTargetAndKeepsItsFilesAside) {
  const fs::path dir = scratch("staged_abandon");
  fs::create_directories(dir / "out");
  std::ofstream(dir / "out" / "report.md") << "complete\n";
  fs::path kept;
  {
    StagedDirectory staged(dir / "out");
    write_file_atomically(staged.path() / "runs.csv", "half\n");
    kept = staged.abandon();
  }
  EXPECT_EQ(read(dir / "out" / "report.md"), "complete\n");
  ASSERT_FALSE(kept.empty());
  EXPECT_EQ(kept.filename().string().rfind("out.incomplete-", 0), 0U) << kept;
  EXPECT_EQ(read(kept / "runs.csv"), "half\n");
  { StagedDirectory nothing(dir / "out"); }  // wrote nothing: leaves nothing
  EXPECT_EQ(entries(dir).size(), 3U);        // .out.lock, out, out.incomplete-…
  std::ofstream(dir / "a_file") << "x";
  EXPECT_THROW(StagedDirectory(dir / "a_file"), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace trady
