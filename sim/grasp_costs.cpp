#include "sim/grasp_costs.hpp"

#include "core/tov_cost.hpp"

namespace tov {

std::unique_ptr<GraspCost> makeTovCost(const GraspCostContext& context) {
  return std::make_unique<TovCost>(context.chain, context.tov);
}

std::vector<NamedCost> namedCosts(const std::vector<OwnedCost>& owned) {
  std::vector<NamedCost> named;
  for (const OwnedCost& c : owned) named.push_back({c.kind, c.cost.get()});
  return named;
}

std::array<const GraspCost*, kGraspCostCount> cueCostsByKind(const std::vector<OwnedCost>& owned) {
  std::array<const GraspCost*, kGraspCostCount> by_kind{};
  for (const OwnedCost& c : owned) by_kind[static_cast<std::size_t>(c.kind)] = c.cost.get();
  return by_kind;
}

}  // namespace tov
