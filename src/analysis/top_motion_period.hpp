// The period of a prescribed top's motion when it has one: a sinusoid whose moving axes share
// one period (a circle, an ellipse, a line). The cycles of cycle_maxima.hpp are its periods,
// counted from t = 0, where every axis' phase is the one the scene gives.
#pragma once

#include <optional>

#include "core/model/model_def.hpp"

namespace buoysim {

// The motion's period T (s); nothing for a free buoy, a table, an airy_particle top, a
// sinusoid that does not move, or one whose moving axes have different periods.
std::optional<double> periodicTopMotionPeriod_s(const TopDef& top);

}  // namespace buoysim
