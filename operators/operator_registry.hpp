// The operators a scenario can name (`haptic.operator`), in one table in the manner of MJPC's
// tasks.cc: per operator its kind, its name, the `haptic:` key of its options and its factory.
// The scenario's name table (kOperatorKindNames) is made from this table, so a name is written
// once. A new operator is its own files (a subclass of operators/operator.hpp with a factory taking
// the OperatorContext) plus three lines here: its header's include, its enumerator and its entry.
#pragma once

#include <cstddef>
#include <iterator>
#include <memory>

#include "core/enum_names.hpp"
#include "operators/human_operator.hpp"
#include "operators/operator.hpp"
#include "operators/operator_context.hpp"

namespace tov {

/// In the order of kOperators.
enum class OperatorKind { kPassive, kScripted, kHuman };

/// One registered operator.
struct OperatorEntry {
  OperatorKind kind;
  const char* name;     ///< as `haptic.operator` spells it
  const char* options;  ///< the `haptic:` key of its options (OperatorOptions), "" if none
  std::unique_ptr<Operator> (*make)(const OperatorContext& context);
};

inline constexpr OperatorEntry kOperators[] = {
    {OperatorKind::kPassive, "passive", "passive", &makePassiveFollower},
    {OperatorKind::kScripted, "scripted", "human", &makeScriptedOperator},
    {OperatorKind::kHuman, "human", "human", &makeHumanOperator},
};

static_assert(kindsInOrder(kOperators), "kOperators: entry i needs the kind numbered i");

namespace detail {
inline constexpr auto kOperatorNameTable = registryNames<OperatorKind>(kOperators);
}  // namespace detail

/// {kind, name} of every entry, in order: the table the scenario's `operator:` key is read by.
inline constexpr const auto& kOperatorKindNames = detail::kOperatorNameTable.names;

/// The entry of `kind`. Throws std::invalid_argument for a kind without one.
const OperatorEntry& operatorEntry(OperatorKind kind);

}  // namespace tov
