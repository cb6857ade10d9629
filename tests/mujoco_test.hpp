// The MuJoCo test fixture: every test that steps MuJoCo derives from it, so that a MuJoCo warning
// fails the test (in the style of MuJoCo's own fixtures).
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "sim/mujoco_model.hpp"
#include "test_support.hpp"

namespace tov::test {

/// Every MuJoCo warning becomes a test failure (in the style of MuJoCo's own test fixtures).
class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    warnings().clear();
    mju_user_warning = [](const char* msg) { warnings().push_back(msg); };
  }
  void TearDown() override {
    mju_user_warning = nullptr;
    for (const std::string& w : warnings()) ADD_FAILURE() << "MuJoCo warning: " << w;
  }
  /// Fails for any warning counter set in `d`.
  static void expectNoDataWarnings(const mjData* d) {
    for (int i = 0; i < mjNWARNING; ++i) EXPECT_EQ(d->warning[i].number, 0) << "MuJoCo mjData warning " << i;
  }
  static std::vector<std::string>& warnings() {
    static std::vector<std::string> w;
    return w;
  }
};

}  // namespace tov::test
