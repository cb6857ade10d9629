#include "operators/operator_registry.hpp"

#include <stdexcept>
#include <string>

namespace tov {

const OperatorEntry& operatorEntry(OperatorKind kind) {
  const auto i = static_cast<std::size_t>(kind);
  if (i >= std::size(kOperators))
    throw std::invalid_argument("no registered operator of kind " + std::to_string(static_cast<int>(kind)));
  return kOperators[i];
}

}  // namespace tov
