// A batch whose output disk fills up: one error line and a non-zero exit, no truncated CSV or
// JSON where a good one is expected, no temporaries left behind, and once there is space again
// the batch resumes and ends with the files of a batch that never ran out. The small disk is a
// tmpfs mounted for the test (root only: skipped where mounting is not allowed). A file-size
// limit (ulimit -f) is met the same way.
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

/// `tovsim run` of 3 people (6 trials, with traces) on one thread into `out`, under a file-size
/// limit of `limit_kib` KiB if positive; returns the exit code (128 + N for signal N), stderr in
/// `err`.
int runBatch(const fs::path& out, std::string& err, int limit_kib = 0) {
  const fs::path err_file = fs::temp_directory_path() / ("tov_disk_full_err_" + std::to_string(::getpid()));
  const std::string run = "exec " + std::string(TOVSIM_EXE) + " run " + TOV_SOURCE_DIR + "/scenarios/exp2_T3.yaml" +
                          " --trials 3 --seed 2 --threads 1 --out " + out.string() + " > /dev/null";
  const std::string limit = limit_kib > 0 ? "ulimit -f " + std::to_string(limit_kib) + "; " : "";
  // The limit in a subshell: stderr's own file is opened outside it.
  const std::string cmd = "(" + limit + run + ") 2> " + err_file.string();
  const int status = std::system(cmd.c_str());
  err = fileText(err_file);
  fs::remove(err_file);
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : WEXITSTATUS(status);
}

/// Every file under `cut` is whole (the same bytes as its twin under `whole`) and no temporary is
/// left; returns the number of trial records among them.
int expectOnlyWholeFiles(const fs::path& cut, const fs::path& whole) {
  int records = 0;
  for (const auto& e : fs::recursive_directory_iterator(cut)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << "temporary left: " << e.path();
    if (!e.is_regular_file() || name == "batch.json") continue;
    EXPECT_EQ(fileText(e.path()), fileText(whole / fs::relative(e.path(), cut))) << e.path();
    records += e.path().parent_path().filename() == "jobs";
  }
  return records;
}

/// The last line of `err` is the one error line and names `reason`.
void expectOneErrorLine(const std::string& err, const std::string& reason) {
  const std::string last = err.substr(err.rfind('\n', err.size() - 2) + 1);
  EXPECT_EQ(last.rfind("tovsim: error: ", 0), 0u) << err;
  EXPECT_NE(last.find(reason), std::string::npos) << err;
  EXPECT_EQ(err.find("error"), err.rfind("error")) << "one error line: " << err;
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
  expectOneErrorLine(err, "No space left on device");
  EXPECT_FALSE(fs::exists(cut / "trials.csv"));
  // Whatever is there is whole: the same bytes as in the batch that had space.
  const int records = expectOnlyWholeFiles(cut, base / "whole");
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

TEST(CliDiskFull, AFileSizeLimitStopsTheBatchCleanlyAndItResumesWithoutTheLimit) {
  const fs::path base = fs::temp_directory_path() / ("tov_file_limit_" + std::to_string(::getpid()));
  fs::remove_all(base);
  std::string err;
  ASSERT_EQ(runBatch(base / "whole", err), 0) << err;
  // 8 KiB: the batch description and the records fit, a trial's trace (about 0.3 MB) does not.
  const fs::path cut = base / "limited";
  EXPECT_EQ(runBatch(cut, err, 8), 1) << "not killed by SIGXFSZ (exit 153): " << err;
  expectOneErrorLine(err, "File too large");
  EXPECT_FALSE(fs::exists(cut / "trials.csv"));
  const int records = expectOnlyWholeFiles(cut, base / "whole");
  EXPECT_LT(records, 6);
  ASSERT_EQ(runBatch(cut, err), 0) << err;
  EXPECT_EQ(fileText(base / "whole" / "trials.csv"), fileText(cut / "trials.csv"));
  EXPECT_EQ(fileText(base / "whole" / "summary.json"), fileText(cut / "summary.json"));
  fs::remove_all(base);
}

}  // namespace
