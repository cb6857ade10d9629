// Key sweeps (study/key_sweep.hpp): parsing an axis (commas inside lists and quotes belong to the
// value), the product's order, the folder names and the index.
#include <algorithm>

#include <gtest/gtest.h>

#include "config/yaml_strict.hpp"
#include "study/key_sweep.hpp"

namespace tov {
namespace {

TEST(KeySweep, AnAxisSplitsAtTheCommasOutsideListsAndQuotes) {
  const SweepAxis a = parseSweepAxis("object.pose=[0.6,-0.2,0.025,1,0,0,0],[0.5,-0.2,0.025,1,0,0,0]");
  EXPECT_EQ(a.key, "object.pose");
  EXPECT_EQ(a.values, (std::vector<std::string>{"[0.6,-0.2,0.025,1,0,0,0]", "[0.5,-0.2,0.025,1,0,0,0]"}));
  EXPECT_EQ(parseSweepAxis("name='a,b',c").values, (std::vector<std::string>{"'a,b'", "c"}));
  EXPECT_EQ(parseSweepAxis("haptic.cue_tov={samples: 20, quadrature: simpson},{samples: 50}").values,
            (std::vector<std::string>{"{samples: 20, quadrature: simpson}", "{samples: 50}"}));
  for (const char* bad : {"tov.samples", "=1,2", "tov.samples=", "tov.samples=1,,2", "tov.samples=1,2,1"})
    EXPECT_THROW(parseSweepAxis(bad), ConfigError) << bad;
}

TEST(KeySweep, ThePointsAreTheProductTheFirstAxisSlowest) {
  const std::vector<SweepAxis> axes{{"a", {"1", "2"}}, {"b.c", {"x", "y", "z"}}};
  const auto points = sweepPoints(axes);
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[0], (std::vector<std::string>{"a=1", "b.c=x"}));
  EXPECT_EQ(points[2], (std::vector<std::string>{"a=1", "b.c=z"}));
  EXPECT_EQ(points[3], (std::vector<std::string>{"a=2", "b.c=x"}));
  EXPECT_EQ(sweepPointFolder(points[5]), "a=2,b.c=z");
  EXPECT_EQ(sweepPointFolder({"object.pose=[0.6, -0.2]"}), "object.pose=_0.6__-0.2_");
  const std::string index = sweepIndexCsv(axes, points);
  EXPECT_EQ(index.substr(0, index.find("2,")),
            "point,folder,\"a\",\"b.c\"\n0,\"a=1,b.c=x\",\"1\",\"x\"\n1,\"a=1,b.c=y\",\"1\",\"y\"\n");
  EXPECT_EQ(std::count(index.begin(), index.end(), '\n'), 7);
  EXPECT_THROW(sweepPoints({{"a", {"1"}}, {"a", {"2"}}}), ConfigError);
}

}  // namespace
}  // namespace tov
