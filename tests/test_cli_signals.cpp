// A batch stopped by a signal, as a user's Ctrl-C or a scheduler's SIGTERM would: it stops at the
// next trial boundary, keeps every finished record, says how to resume and exits 128 + the
// signal; resumed, it ends with the same files as a batch never stopped. A second signal stops it
// at once, and still no finished record is lost.
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>
#include "test_files.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kScenario = std::string(TOV_SOURCE_DIR) + "/scenarios/exp2_T3.yaml";

using tov::test::fileText;

int records(const fs::path& dir) {
  int n = 0;
  if (fs::exists(dir / "jobs"))
    for (const auto& e : fs::directory_iterator(dir / "jobs")) n += e.path().extension() == ".json";
  return n;
}

/// `tovsim run` of 3 people (6 trials) on one thread into `out`, stderr into `err`.
pid_t startBatch(const fs::path& out, const fs::path& err) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    ::execl(TOVSIM_EXE, TOVSIM_EXE, "run", kScenario.c_str(), "--trials", "3", "--seed", "2", "--threads", "1",
            "--no-traces", "--out", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

/// Waits (30 s at most) until the batch in `out` has written its first record.
bool waitForFirstRecord(const fs::path& out) {
  for (int k = 0; k < 3000 && records(out) == 0; ++k) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return records(out) > 0;
}

int runToEnd(const fs::path& out, const fs::path& err) {
  const std::string cmd = std::string(TOVSIM_EXE) + " run " + kScenario +
                          " --trials 3 --seed 2 --threads 1 --no-traces --out " + out.string() + " 2>" + err.string();
  return WEXITSTATUS(std::system(cmd.c_str()));
}

class CliSignals : public ::testing::TestWithParam<int> {};

TEST_P(CliSignals, StopsAtATrialBoundaryKeepsTheRecordsAndResumes) {
  const int signo = GetParam();
  const fs::path base =
      fs::temp_directory_path() / ("tov_signal_" + std::to_string(::getpid()) + "_" + std::to_string(signo));
  fs::remove_all(base);
  fs::create_directories(base);
  ASSERT_EQ(runToEnd(base / "whole", base / "whole.err"), 0);

  const pid_t pid = startBatch(base / "cut", base / "cut.err");
  ASSERT_TRUE(waitForFirstRecord(base / "cut"));
  ::kill(pid, signo);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of stopping";
  EXPECT_EQ(WEXITSTATUS(status), 128 + signo);
  const std::string err = fileText(base / "cut.err");
  EXPECT_NE(err.find("run the same command again to resume"), std::string::npos) << err;
  const int kept = records(base / "cut");
  EXPECT_GE(kept, 1);
  EXPECT_LT(kept, 6) << "the batch should have stopped before its end";
  EXPECT_FALSE(fs::exists(base / "cut" / "trials.csv")) << "no partial trials.csv where the whole one goes";

  ASSERT_EQ(runToEnd(base / "cut", base / "resume.err"), 0);
  EXPECT_NE(fileText(base / "resume.err").find("resuming: " + std::to_string(kept) + " of 6"), std::string::npos);
  EXPECT_EQ(fileText(base / "whole" / "trials.csv"), fileText(base / "cut" / "trials.csv"));
  EXPECT_EQ(fileText(base / "whole" / "summary.json"), fileText(base / "cut" / "summary.json"));
  fs::remove_all(base);
}

INSTANTIATE_TEST_SUITE_P(IntAndTerm, CliSignals, ::testing::Values(SIGINT, SIGTERM));

TEST(CliSignalsTwice, TheSecondSignalStopsAtOnceAndNoFinishedRecordIsLost) {
  const fs::path base = fs::temp_directory_path() / ("tov_signal_twice_" + std::to_string(::getpid()));
  // The second signal must land while the trial under way still runs (a few ms after the
  // first); should that trial finish first, the batch stops cleanly instead: try again.
  bool killed = false;
  for (int attempt = 0; attempt < 5 && !killed; ++attempt) {
    fs::remove_all(base);
    fs::create_directories(base);
    const pid_t pid = startBatch(base / "cut", base / "cut.err");
    ASSERT_TRUE(waitForFirstRecord(base / "cut"));
    ::kill(pid, SIGINT);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    ::kill(pid, SIGINT);
    int status = 0;
    ::waitpid(pid, &status, 0);
    killed = WIFSIGNALED(status) && WTERMSIG(status) == SIGINT;
  }
  ASSERT_TRUE(killed) << "the second SIGINT never ended the process at once";
  const int kept = records(base / "cut");
  EXPECT_GE(kept, 1);
  for (const auto& e : fs::directory_iterator(base / "cut" / "jobs"))
    if (e.path().extension() == ".json") {
      EXPECT_NO_THROW(nlohmann::json::parse(fileText(e.path()))) << e.path();
    }
  ASSERT_EQ(runToEnd(base / "cut", base / "resume.err"), 0);
  EXPECT_NE(fileText(base / "resume.err").find("resuming: " + std::to_string(kept) + " of 6"), std::string::npos);
  fs::remove_all(base);
}

}  // namespace
