// The words of the model's enums, as scenes, summaries and reports write them ("synthetic",
// "airy_particle"). The enums themselves are defined in model_def.hpp.
#pragma once

namespace buoysim {

// Scoped enums have int as their fixed underlying type, so they can be declared here.
enum class TensionLaw;
enum class TopType;
enum class AnchorType;
enum class BuoyModelType;
enum class WindProfileType;
enum class TopMotionType;
enum class DragModel;
enum class DampingActs;
enum class WaveType;
enum class WaveKinematics;
enum class CurrentProfileType;

const char* toString(TensionLaw law);
const char* toString(TopType type);
const char* toString(AnchorType type);
const char* toString(BuoyModelType model);
const char* toString(WindProfileType profile);
const char* toString(TopMotionType type);
const char* toString(DragModel model);
const char* toString(DampingActs acts);
const char* toString(WaveType type);
const char* toString(WaveKinematics rule);
const char* toString(CurrentProfileType type);

}  // namespace buoysim
