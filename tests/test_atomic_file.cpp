// Atomic result files: a write lands whole or not at all, and the temporaries a killed run leaves
// are told from those of a live one.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include "core/atomic_file.hpp"

namespace {

namespace fs = std::filesystem;

void touch(const fs::path& p) { std::ofstream(p) << "partial"; }

TEST(AtomicFile, WritesTheWholeFileAndLeavesNoTemporary) {
  const fs::path dir = fs::temp_directory_path() / ("tov_atomic_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  tov::writeFileAtomic((dir / "a" / "b.csv").string(), "x,y\n1,2\n");
  std::ifstream in(dir / "a" / "b.csv");
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(all, "x,y\n1,2\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "a"), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

TEST(AtomicFile, RemovesOnlyTheTemporariesOfProcessesThatAreGone) {
  const fs::path dir = fs::temp_directory_path() / ("tov_stale_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // A pid that is certainly gone: a child that has exited and been reaped.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  const std::string gone = std::to_string(child), alive = std::to_string(::getpid());
  touch(dir / ("trials.csv.tmp." + gone + ".3"));
  touch(dir / ("batch.json.tmp." + gone + ".claim"));
  touch(dir / ("summary.json.tmp." + alive + ".0"));  // this run's own, still being written
  touch(dir / "trials.csv");                          // results are never touched
  touch(dir / "notes.tmp.txt");                       // not a temporary's name
  EXPECT_EQ(tov::removeStaleTemporaries(dir.string()), 2);
  EXPECT_FALSE(fs::exists(dir / ("trials.csv.tmp." + gone + ".3")));
  EXPECT_FALSE(fs::exists(dir / ("batch.json.tmp." + gone + ".claim")));
  EXPECT_TRUE(fs::exists(dir / ("summary.json.tmp." + alive + ".0")));
  EXPECT_TRUE(fs::exists(dir / "trials.csv"));
  EXPECT_TRUE(fs::exists(dir / "notes.tmp.txt"));
  EXPECT_EQ(tov::removeStaleTemporaries((dir / "missing").string()), 0);
  fs::remove_all(dir);
}

}  // namespace
