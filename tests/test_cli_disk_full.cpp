// A batch whose output disk fills up: one error line and a non-zero exit, no truncated CSV or
// JSON where a good one is expected, no temporaries left behind, and once there is space again
// the batch resumes and ends with the files of a batch that never ran out. The small disk is a
// tmpfs mounted for the test (root only: skipped where mounting is not allowed).
#include <sys/mount.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include "test_files.hpp"

namespace {

namespace fs = std::filesystem;

using tov::test::fileText;

/// `tovsim run` of 3 people (6 trials, with traces) on one thread into `out`; returns the exit
/// code, stderr in `err`.
int runBatch(const fs::path& out, std::string& err) {
  const fs::path err_file = fs::temp_directory_path() / ("tov_disk_full_err_" + std::to_string(::getpid()));
  const std::string cmd = std::string(TOVSIM_EXE) + " run " + TOV_SOURCE_DIR + "/scenarios/exp2_T3.yaml" +
                          " --trials 3 --seed 2 --threads 1 --out " + out.string() + " > /dev/null 2> " +
                          err_file.string();
  const int status = std::system(cmd.c_str());
  err = fileText(err_file);
  fs::remove(err_file);
  return WEXITSTATUS(status);
}

TEST(CliDiskFull, AFullDiskStopsTheBatchCleanlyAndItResumesOnceThereIsSpace) {
  const fs::path base = fs::temp_directory_path() / ("tov_disk_full_" + std::to_string(::getpid()));
  fs::remove_all(base);
  fs::create_directories(base / "small");
  std::string err;
  ASSERT_EQ(runBatch(base / "whole", err), 0) << err;

  // About two trials' traces fit (each is about 0.3 MB).
  if (::mount("tmpfs", (base / "small").c_str(), "tmpfs", 0, "size=700k") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
  const fs::path cut = base / "small" / "batch";
  const int code = runBatch(cut, err);
  EXPECT_EQ(code, 1) << err;
  const std::string last = err.substr(err.rfind('\n', err.size() - 2) + 1);
  EXPECT_EQ(last.rfind("tovsim: error: ", 0), 0u) << err;
  EXPECT_NE(last.find("No space left on device"), std::string::npos) << err;
  EXPECT_EQ(err.find("error"), err.rfind("error")) << "one error line: " << err;
  EXPECT_FALSE(fs::exists(cut / "trials.csv"));
  int records = 0;
  for (const auto& e : fs::recursive_directory_iterator(cut)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << "temporary left: " << e.path();
    if (!e.is_regular_file() || name == "batch.json") continue;
    // Whatever is there is whole: the same bytes as in the batch that had space.
    const fs::path twin = base / "whole" / fs::relative(e.path(), cut);
    EXPECT_EQ(fileText(e.path()), fileText(twin)) << e.path();
    records += e.path().parent_path().filename() == "jobs";
  }
  EXPECT_LT(records, 6);

  // Space again: the same command resumes and ends as the batch that never ran out.
  ASSERT_EQ(::mount("tmpfs", (base / "small").c_str(), "tmpfs", MS_REMOUNT, "size=20m"), 0);
  ASSERT_EQ(runBatch(cut, err), 0) << err;
  if (records > 0) {
    EXPECT_NE(err.find("resuming: " + std::to_string(records) + " of 6"), std::string::npos) << err;
  }
  EXPECT_EQ(fileText(base / "whole" / "trials.csv"), fileText(cut / "trials.csv"));
  EXPECT_EQ(fileText(base / "whole" / "summary.json"), fileText(cut / "summary.json"));
  ::umount((base / "small").c_str());
  fs::remove_all(base);
}

}  // namespace
