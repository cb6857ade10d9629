// TovScore's columns, one fragment that every table listing a grasp's TOV score splices in
// (study/columns.hpp), so the three are in the same order and exist together everywhere.
#pragma once

#include "core/tov_score.hpp"
#include "study/columns.hpp"

namespace tov {

/// How a table names TovScore's columns (the tables spell them differently; each keeps its own).
struct TovScoreNames {
  ColumnName H, joint_velocity_integral, min_singular_value;
};

/// The JSON keys `tovsim optimize --json` and the optimum experiment give a score.
inline constexpr TovScoreNames kTovScoreKeys = {
    {nullptr, "H"}, {nullptr, "joint_velocity_integral"}, {nullptr, "min_singular_value"}};

/// The columns H, joint-velocity integral and sigma_min of the score r.*First.*Rest... (a
/// member, or a member's member, as field addresses it), named by `names`, their CSV cells empty
/// where `exists` is false (null: the score always exists).
template <auto First, auto... Rest>
Columns<columns_detail::RecordOf<First>> tovScoreColumns(
    const TovScoreNames& names, bool (*exists)(const columns_detail::RecordOf<First>&) = nullptr) {
  return {
      field<First, Rest..., &TovScore::H>(names.H.csv, names.H.json).when(exists),
      field<First, Rest..., &TovScore::joint_velocity_integral>(names.joint_velocity_integral.csv,
                                                                names.joint_velocity_integral.json)
          .when(exists),
      field<First, Rest..., &TovScore::min_singular_value>(names.min_singular_value.csv, names.min_singular_value.json)
          .when(exists)};
}

}  // namespace tov
