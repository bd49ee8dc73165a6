#include "core/model/model_names.hpp"

#include "core/model/model_def.hpp"

namespace buoysim {

const char* toString(TensionLaw law) {
  switch (law) {
    case TensionLaw::Linear: return "linear";
    case TensionLaw::Synthetic: return "synthetic";
  }
  return "unknown";
}

const char* toString(TopType type) {
  switch (type) {
    case TopType::Buoy: return "buoy";
    case TopType::Prescribed: return "prescribed";
  }
  return "unknown";
}

const char* toString(AnchorType type) {
  switch (type) {
    case AnchorType::Fixed: return "fixed";
    case AnchorType::Sinker: return "sinker";
  }
  return "unknown";
}

const char* toString(WindProfileType profile) {
  switch (profile) {
    case WindProfileType::Uniform: return "uniform";
    case WindProfileType::Power: return "power";
  }
  return "unknown";
}

const char* toString(BuoyModelType model) {
  switch (model) {
    case BuoyModelType::Point: return "point";
    case BuoyModelType::Spar: return "spar";
  }
  return "unknown";
}

const char* toString(TopMotionType type) {
  switch (type) {
    case TopMotionType::Sinusoid: return "sinusoid";
    case TopMotionType::AiryParticle: return "airy_particle";
    case TopMotionType::Table: return "table";
  }
  return "unknown";
}

const char* toString(DragModel model) {
  switch (model) {
    case DragModel::LoadingFunctions: return "loading_functions";
    case DragModel::Morison: return "morison";
  }
  return "unknown";
}

const char* toString(DampingActs acts) {
  switch (acts) {
    case DampingActs::WhileTaut: return "while_taut";
    case DampingActs::Always: return "always";
  }
  return "unknown";
}

const char* toString(WaveType type) {
  switch (type) {
    case WaveType::None: return "none";
    case WaveType::Airy: return "airy";
    case WaveType::Jonswap: return "jonswap";
    case WaveType::Spectrum: return "spectrum";
    case WaveType::Record: return "record";
  }
  return "unknown";
}

const char* toString(WaveKinematics rule) {
  switch (rule) {
    case WaveKinematics::Wheeler: return "wheeler";
    case WaveKinematics::Clamp: return "clamp";
  }
  return "unknown";
}

const char* toString(CurrentProfileType type) {
  switch (type) {
    case CurrentProfileType::Uniform: return "uniform";
    case CurrentProfileType::Power: return "power";
    case CurrentProfileType::Table: return "table";
  }
  return "unknown";
}

}  // namespace buoysim
