// `tovsim run --sweep key=v1,v2,...` (repeatable): the cartesian product of scenario keys' values,
// each point a batch of its own (a resumable haptic batch, or execution trials) in a folder named
// by its values, and one index of all of them (docs/design.md section 7, "Key sweeps").
#pragma once

#include <string>
#include <vector>

namespace tov {

/// One swept key and its values, each YAML text as --set takes it.
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

/// "key=v1,v2,...": the values split at the commas outside brackets, braces and quotes, so that a
/// value may be a list (`object.pose=[0.6,-0.2,0.025,1,0,0,0],[0.5,-0.2,0.025,1,0,0,0]`). Throws
/// ConfigError naming the option for a missing '=', an empty key or value, or a repeated value.
SweepAxis parseSweepAxis(const std::string& text);

/// The points of the product, the first axis slowest: each its "key=value" overrides, in axis
/// order. Throws ConfigError if two axes sweep one key.
std::vector<std::vector<std::string>> sweepPoints(const std::vector<SweepAxis>& axes);

/// A point's folder name: its "key=value" overrides joined by ',', each character that is not a
/// letter, digit or one of ._=+- replaced by '_' ("haptic.cue_gains.rotation=0.05,tov.samples=30").
std::string sweepPointFolder(const std::vector<std::string>& point);

/// index.csv of a sweep: one row per point, in order, with its folder (relative to the sweep's)
/// and the value of each axis as given.
std::string sweepIndexCsv(const std::vector<SweepAxis>& axes, const std::vector<std::vector<std::string>>& points);

}  // namespace tov
