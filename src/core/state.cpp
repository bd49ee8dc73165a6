#include "state.hpp"

namespace buoysim {

Vec2 State::position_m(const Model& model, int node) const {
  if (node >= model.freeNodeCount()) return model.anchor_m;
  return {y[StateLayout::kPerNode * node + StateLayout::kX], y[StateLayout::kPerNode * node + StateLayout::kZ]};
}

Vec2 State::velocity_m_s(const Model& model, int node) const {
  if (node >= model.freeNodeCount()) return {};
  return {y[StateLayout::kPerNode * node + StateLayout::kVX], y[StateLayout::kPerNode * node + StateLayout::kVZ]};
}

}  // namespace buoysim
