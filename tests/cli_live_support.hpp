// What the command-line tests of `tovsim live` share: running shell lines, the test's own UDP
// ports and folder, reading CSV files.
#pragma once

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "test_files.hpp"

namespace tov::test::live {

namespace fs = std::filesystem;

struct Proc {
  int exit_code = -1;
  std::string out, err;
};

inline fs::path testDir() {
  const fs::path dir = fs::temp_directory_path() / ("tov_live_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

/// Runs a shell command line, capturing stdout and stderr.
inline Proc shell(const std::string& line) {
  static int counter = 0;
  const fs::path dir = testDir();
  const std::string out = (dir / ("out" + std::to_string(counter) + ".txt")).string();
  const std::string err = (dir / ("err" + std::to_string(counter++) + ".txt")).string();
  const std::string script = (dir / ("cmd" + std::to_string(counter - 1) + ".sh")).string();
  {
    std::ofstream f(script);
    f << line << "\n";
  }
  const std::string cmd = "bash " + script + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  Proc r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = tov::test::fileText(out);
  r.err = tov::test::fileText(err);
  return r;
}

inline std::string src(const std::string& p) { return std::string(TOV_SOURCE_DIR) + "/" + p; }
inline const std::string kExe = TOVSIM_EXE;

/// UDP port k (0 <= k < 10) of this test process: ten of its own per process, so that test processes
/// running at once (ctest -j, nearby pids) never share one.
inline int port(int k) { return 20000 + static_cast<int>(::getpid() % 4000) * 10 + k; }

/// `tovsim live` in the background, then the client; waits for both. The live command's output
/// goes to live.out / live.err in the test folder, the client's to this Proc.
inline Proc liveWithClient(const std::string& live_args, const std::string& client_args, Proc& live) {
  const fs::path dir = testDir();
  const std::string lo = (dir / "live.out").string(), le = (dir / "live.err").string();
  // The client in SCHED_FIFO where allowed, so that the machine's stalls do not silence it.
  const Proc client =
      shell(kExe + " live " + live_args + " >" + lo + " 2>" + le +
            " & pid=$!; sleep 0.5; $(chrt -f 10 true 2>/dev/null && echo chrt -f 10) python3 " +
            src("scripts/live_client.py") + " " + client_args + "; rc=$?; wait $pid; echo live_rc=$?; exit $rc");
  live.out = tov::test::fileText(lo);
  live.err = tov::test::fileText(le);
  const std::smatch m = [&] {
    std::smatch s;
    std::regex_search(client.out, s, std::regex("live_rc=(\\d+)"));
    return s;
  }();
  live.exit_code = m.empty() ? -1 : std::stoi(m[1]);
  return client;
}

/// A CSV as rows of column -> cell.
inline std::vector<std::map<std::string, std::string>> readCsv(const fs::path& p) {
  std::vector<std::map<std::string, std::string>> rows;
  std::stringstream in(tov::test::fileText(p));
  std::string line;
  std::vector<std::string> header;
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char c : l) {
      if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted) {
        cells.push_back(cell);
        cell.clear();
      } else
        cell += c;
    }
    cells.push_back(cell);
    return cells;
  };
  if (!std::getline(in, line)) return rows;
  header = split(line);
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

inline double num(const std::map<std::string, std::string>& row, const std::string& key) {
  const auto it = row.find(key);
  return it == row.end() || it->second.empty() ? NAN : std::stod(it->second);
}

inline double number(const std::string& text, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(pattern))) return NAN;
  return std::stod(m[1]);
}

}  // namespace tov::test::live
