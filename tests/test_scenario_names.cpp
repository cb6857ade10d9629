// Every value <-> name table of an enum that files spell: each name maps back to its value, each
// value to its name, none twice, and the names are those the files have always used.
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "config/scenario.hpp"
#include "core/grasp_admissibility.hpp"
#include "core/tov.hpp"
#include "sim/haptic_trial.hpp"

namespace tov {
namespace {

/// The table's names in order, after checking that it round-trips and repeats nothing.
template <typename T, std::size_t N>
std::vector<std::string> roundTrip(const Named<T> (&table)[N]) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < N; ++i) {
    const Named<T>& e = table[i];
    const T* back = valueIn(table, e.name);
    EXPECT_TRUE(back && *back == e.value) << e.name;
    EXPECT_STREQ(nameIn(table, e.value), e.name);
    for (std::size_t j = 0; j < i; ++j) EXPECT_FALSE(table[j].value == e.value) << e.name << ": a value twice";
    EXPECT_TRUE(seen.insert(e.name).second) << e.name << ": a name twice";
    names.push_back(e.name);
  }
  EXPECT_EQ(valueIn(table, "no such name"), nullptr);
  return names;
}

using Names = std::vector<std::string>;

TEST(NameTables, RoundTripWithTheNamesFilesUse) {
  EXPECT_EQ(roundTrip(kQuadratureNames), (Names{"trapezoid", "simpson"}));
  EXPECT_EQ(roundTrip(kGradientMethodNames), (Names{"exact", "paper", "none"}));
  EXPECT_EQ(roundTrip(kInfeasibilityNames), (Names{"ok", "ik_failed", "joint_limit", "singular", "ik_branch_jump"}));
  EXPECT_EQ(roundTrip(kJointLimitNames), (Names{"hard", "soft"}));
  EXPECT_EQ(roundTrip(kTaskSpaceNames), (Names{"spatial", "planar_xz"}));
  EXPECT_EQ(roundTrip(kGraspFaultNames), (Names{"not_checked", "ok", "no_graspable_faces", "opening", "outside_extent",
                                                "approach_tilt", "table_collision"}));
  EXPECT_EQ(roundTrip(kOperatorKindNames), (Names{"passive", "scripted", "human"}));
  EXPECT_EQ(roundTrip(kCueConditionNames),
            (Names{"unguided", "guided", "guided_raw", "guided_admissible", "guided_effort"}));
  EXPECT_EQ(roundTrip(kPathTypeNames), (Names{"screw", "piecewise", "arc"}));
  EXPECT_EQ(roundTrip(kCueLawNames), (Names{"raw", "admissible", "barrier"}));
  EXPECT_EQ(roundTrip(kGraspCostNames), (Names{"tov", "effort", "force"}));
}

TEST(NameTables, NameFunctionsReadTheTables) {
  for (const auto& e : kQuadratureNames) EXPECT_STREQ(quadratureName(e.value), e.name);
  for (const auto& e : kGradientMethodNames) EXPECT_STREQ(gradientName(e.value), e.name);
  for (const auto& e : kInfeasibilityNames) EXPECT_STREQ(infeasibilityName(e.value), e.name);
  for (const auto& e : kGraspFaultNames) EXPECT_STREQ(graspFaultName(e.value), e.name);
  for (const auto& e : kCueConditionNames) EXPECT_STREQ(conditionName(e.value), e.name);
  for (const auto& e : kCueLawNames) EXPECT_STREQ(cueLawName(e.value), e.name);
  EXPECT_STREQ(infeasibilityName(static_cast<Infeasibility>(99)), "unknown");
}

TEST(NameTables, EveryEnumeratorHasAName) {
  // The enums number their enumerators from 0 without gaps: the tables cover 0..last.
  EXPECT_EQ(std::size(kInfeasibilityNames), static_cast<std::size_t>(Infeasibility::kBranchJump) + 1);
  EXPECT_EQ(std::size(kGraspFaultNames), static_cast<std::size_t>(GraspFault::kTableCollision) + 1);
  EXPECT_EQ(std::size(kGradientMethodNames), static_cast<std::size_t>(GradientMethod::kNone) + 1);
  EXPECT_EQ(std::size(kQuadratureNames), static_cast<std::size_t>(Quadrature::kSimpson) + 1);
  EXPECT_EQ(std::size(kOperatorKindNames), static_cast<std::size_t>(OperatorKind::kHuman) + 1);
  EXPECT_EQ(std::size(kCueConditionNames), static_cast<std::size_t>(CueCondition::kGuidedEffort) + 1);
  EXPECT_EQ(std::size(kPathTypeNames), static_cast<std::size_t>(PathType::kArc) + 1);
  EXPECT_EQ(std::size(kCueLawNames), static_cast<std::size_t>(CueLaw::kBarrier) + 1);
  EXPECT_EQ(std::size(kGraspCostNames), static_cast<std::size_t>(GraspCostKind::kForce) + 1);
}

}  // namespace
}  // namespace tov
