// The model's part of the scene file format: one field table per section of a ModelDef and of
// the run's SimulationDef, giving each key, the def member it sets and whether it must be
// written. The scene loader, the --set overrides, the JSON writer and the model's own
// validation (model_validation.cpp, which names keys through key_paths.hpp) all walk these
// tables, so each key is spelt in exactly one place. The key paths are the public contract
// of scene files and summary.json (documented in scenes/README.md). scene/scene_schema.hpp
// adds the sections only a scene has (name, analysis, video, camera).
#pragma once

#include <concepts>
#include <optional>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/model/model_def.hpp"

namespace buoysim {

struct Need {
  enum Kind {
    Optional,  // the def's default applies when the key is absent
    Required,  // the key must be written
    NotUsed,   // meaningless for this record (EA of a synthetic rope): writing it is an error
    NoDefault  // may be written; when it is not, the def's value is unread, not a default
               // (a chain's breaking strength): `check` lists it only when given
  };
  Kind kind = Optional;
  std::string_view why = {};  // for NotUsed: why the key does not apply
};
inline constexpr Need kOptional{};
inline constexpr Need kRequired{Need::Required};

// A segment's 'type' as written. Chain and wire share the linear law (eq. 3); the word is
// kept (SegmentDef::chain) so that reports and drawings can tell them apart.
enum class SegmentType { Synthetic, Chain, Wire };

// The segment's 'type' key sets two members (law and chain); this reference reads and
// writes them as one value. Segment is SegmentDef or const SegmentDef.
template <class Segment>
struct SegmentTypeRef {
  using value_type = SegmentType;
  Segment& segment;

  SegmentType get() const {
    if (segment.law == TensionLaw::Synthetic) return SegmentType::Synthetic;
    return segment.chain ? SegmentType::Chain : SegmentType::Wire;
  }
  void set(SegmentType type) const
    requires(!std::is_const_v<Segment>)
  {
    segment.law = type == SegmentType::Synthetic ? TensionLaw::Synthetic : TensionLaw::Linear;
    segment.chain = type == SegmentType::Chain;
  }
};

// A stand-in for a def member that is read and written through get() and set().
template <class T>
concept FieldProxy = requires(const T& proxy) {
  typename T::value_type;
  proxy.get();
};

// S is the record type, const or not, so one table serves reading and writing.
template <class S, class Record>
concept RecordOf = std::same_as<std::remove_const_t<S>, Record>;

// --- The field tables: field(key, member[, need]) once per key, in documentation order.

template <class S, class Field>
  requires RecordOf<S, WaterDef>
void describe(S& water, Field&& field) {
  field("depth_m", water.depth_m);
  field("density_kg_m3", water.density_kg_m3);
  field("gravity_m_s2", water.gravity_m_s2);
}

template <class S, class Field>
  requires RecordOf<S, WaveDef>
void describe(S& waves, Field&& field) {
  field("type", waves.type);
  // Read after 'type', so a reader knows which keys apply when it gets here.
  const WaveType type = waves.type;
  const bool parametric = type == WaveType::None || type == WaveType::Airy || type == WaveType::Jonswap;
  const bool fromTable = type == WaveType::Spectrum || type == WaveType::Record;
  const bool irregular = type == WaveType::Jonswap || fromTable;
  const bool drawn = type == WaveType::Jonswap || type == WaveType::Spectrum;
  constexpr std::string_view kTableSea = "a 'spectrum' or 'record' sea takes its height and period from its file";
  constexpr std::string_view kRegular = "a regular 'airy' wave has one height, period and direction";
  field("height_m", waves.height_m, parametric ? kOptional : Need{Need::NotUsed, kTableSea});
  field("period_s", waves.period_s, parametric ? kOptional : Need{Need::NotUsed, kTableSea});
  field("peak_enhancement", waves.peak_enhancement,
        type == WaveType::Jonswap ? kOptional : Need{Need::NotUsed, "peak_enhancement (gamma) is for 'type: jonswap'"});
  field("file", waves.file,
        fromTable ? kRequired : Need{Need::NotUsed, "file is for 'type: spectrum' and 'type: record'"});
  field("ramp_s", waves.ramp_s);
  field("direction_deg", waves.direction_deg);
  field("spreading", waves.spreading,
        drawn ? kOptional
              : Need{Need::NotUsed, type == WaveType::Record ? "a record at one point is long-crested" : kRegular});
  field("components", waves.components,
        drawn ? kOptional
              : Need{Need::NotUsed, type == WaveType::Record ? "a record's components are its FFT bins" : kRegular});
  field("frequency_min_Hz", waves.frequency_min_Hz, irregular ? kOptional : Need{Need::NotUsed, kRegular});
  field("frequency_max_Hz", waves.frequency_max_Hz, irregular ? kOptional : Need{Need::NotUsed, kRegular});
  field("seed", waves.seed,
        drawn ? kOptional
              : Need{Need::NotUsed, type == WaveType::Record ? "a record has no random draws" : kRegular});
  field("kinematics", waves.kinematics,
        irregular ? kOptional : Need{Need::NotUsed, "a regular 'airy' wave evaluates its kinematics at max(Z, 0)"});
  field("kinematics_grid", waves.kinematics_grid,
        irregular ? kOptional : Need{Need::NotUsed, "a regular 'airy' wave is one component, summed exactly"});
  field("on_line", waves.on_line);
}

template <class S, class Field>
  requires RecordOf<S, CurrentRowDef>
void describe(S& row, Field&& field) {
  field("depth_m", row.depth_m, kRequired);
  field("speed_m_s", row.speed_m_s, kRequired);
  field("direction_deg", row.direction_deg, kRequired);
}

template <class S, class Field>
  requires RecordOf<S, CurrentDef>
void describe(S& current, Field&& field) {
  field("profile", current.profile);
  // Read after 'profile', so a reader knows which keys apply when it gets here.
  const bool table = current.profile == CurrentProfileType::Table;
  constexpr std::string_view kTableOwn = "a 'table' profile takes speed and direction from its rows";
  field("speed_m_s", current.speed_m_s, table ? Need{Need::NotUsed, kTableOwn} : kOptional);
  field("direction_deg", current.direction_deg, table ? Need{Need::NotUsed, kTableOwn} : kOptional);
  field("power_exponent", current.power_exponent,
        current.profile == CurrentProfileType::Power
            ? kOptional
            : Need{Need::NotUsed, "power_exponent is for 'profile: power'"});
  field("table", current.table,
        table ? kRequired : Need{Need::NotUsed, "table is for 'profile: table'"});
}

template <class S, class Field>
  requires RecordOf<S, WindDef>
void describe(S& wind, Field&& field) {
  field("speed_m_s", wind.speed_m_s);
  field("direction_deg", wind.direction_deg);
  field("reference_height_m", wind.reference_height_m);
  field("profile", wind.profile);
  field("power_exponent", wind.power_exponent,
        wind.profile == WindProfileType::Power ? kOptional : Need{Need::NotUsed, "power_exponent is for 'profile: power'"});
  field("air_density_kg_m3", wind.air_density_kg_m3);
}

template <class S, class Field>
  requires RecordOf<S, SeabedDef>
void describe(S& seabed, Field&& field) {
  field("stiffness_Pa_m", seabed.stiffness_Pa_m);
  // Read after 'stiffness_Pa_m', so a reader knows which way the stiffness is given.
  const bool perArea = seabed.stiffness_Pa_m != 0.0;
  field("stiffness_N_m", seabed.stiffness_N_m,
        perArea ? Need{Need::NotUsed, "the stiffness is already given per unit area (stiffness_Pa_m); give one of the two"}
                : kOptional);
  field("damping_ratio", seabed.damping_ratio);
  field("damping_Pa_s_m", seabed.damping_Pa_s_m,
        seabed.damping_ratio != 0.0
            ? Need{Need::NotUsed, "the damping is already given as a share of critical (damping_ratio); give one of the two"}
        : perArea ? kOptional
                  : Need{Need::NotUsed, "a damping per unit area goes with a stiffness per unit area (stiffness_Pa_m); "
                                        "with stiffness_N_m give damping_ratio"});
  field("friction", seabed.friction);
  field("friction_velocity_m_s", seabed.friction_velocity_m_s);
}

template <class S, class Field>
  requires RecordOf<S, AnchorDef>
void describe(S& anchor, Field&& field) {
  field("type", anchor.type);
  // Read after 'type', so a reader knows which keys apply when it gets here.
  const bool sinker = anchor.type == AnchorType::Sinker;
  const auto forSinker = [sinker](Need need) {
    return sinker ? need : Need{Need::NotUsed, "a 'fixed' anchor is a point; the block's keys are for 'type: sinker'"};
  };
  field("mass_kg", anchor.mass_kg, forSinker(kRequired));
  field("specific_gravity", anchor.specific_gravity, forSinker(kOptional));
  field("friction", anchor.friction, forSinker(kRequired));
  field("footprint_m2", anchor.footprint_m2, forSinker(kOptional));
  field("area_m2", anchor.area_m2, forSinker(kOptional));
  field("drag", anchor.drag, forSinker(kOptional));
}

template <class S, class Field>
  requires RecordOf<S, CylinderDef>
void describe(S& cylinder, Field&& field) {
  field("length_m", cylinder.length_m, kRequired);
  field("diameter_m", cylinder.diameter_m, kRequired);
  field("drag_normal", cylinder.drag_normal);
  field("drag_axial", cylinder.drag_axial);
  field("added_mass_normal", cylinder.added_mass_normal);
  field("added_mass_axial", cylinder.added_mass_axial);
}

template <class S, class Field>
  requires RecordOf<S, SuperstructureDef>
void describe(S& superstructure, Field&& field) {
  field("area_m2", superstructure.area_m2, kRequired);
  field("drag", superstructure.drag);
  field("centre_m", superstructure.centre_m, kRequired);
}

template <class S, class Field>
  requires RecordOf<S, LightDef>
void describe(S& light, Field&& field) {
  field("height_m", light.height_m, kRequired);
  field("vertical_divergence_deg", light.vertical_divergence_deg);
  field("character", light.character);
}

template <class S, class Field>
  requires RecordOf<S, BuoyDef>
void describe(S& buoy, Field&& field) {
  field("model", buoy.model);
  // Read after 'model', so a reader knows which keys apply when it gets here.
  const bool spar = buoy.model == BuoyModelType::Spar;
  const Need pointOnly = spar ? Need{Need::NotUsed, "a spar takes its shape from its cylinders; this key is for "
                                                    "'model: point'"}
                              : kOptional;
  const auto sparOnly = [spar](Need need) {
    return spar ? need : Need{Need::NotUsed, "this key is for 'model: spar'; the point buoy is one cylinder "
                                             "(diameter_m, height_m)"};
  };
  field("mass_kg", buoy.mass_kg);
  field("diameter_m", buoy.diameter_m, pointOnly);
  field("height_m", buoy.height_m, pointOnly);
  field("drag_x", buoy.drag_x, pointOnly);
  field("drag_z", buoy.drag_z, pointOnly);
  field("added_mass_kg", buoy.added_mass_kg, pointOnly);
  field("mast_height_m", buoy.mast_height_m, pointOnly);
  field("cylinders", buoy.cylinders, sparOnly(kRequired));
  field("centre_of_mass_m", buoy.centre_of_mass_m, sparOnly(kRequired));
  field("radius_of_gyration_m", buoy.radius_of_gyration_m, sparOnly(kRequired));
  field("yaw_radius_of_gyration_m", buoy.yaw_radius_of_gyration_m, sparOnly(kRequired));
  field("padeye_m", buoy.padeye_m, sparOnly(kOptional));
  field("strip_length_m", buoy.strip_length_m, sparOnly(kOptional));
  field("superstructure", buoy.superstructure, sparOnly(kOptional));
  field("light", buoy.light, sparOnly(kOptional));
}

template <class S, class Field>
  requires RecordOf<S, AxisSinusoidDef>
void describe(S& axis, Field&& field) {
  field("amplitude_m", axis.amplitude_m);
  field("period_s", axis.period_s);
  field("phase_deg", axis.phase_deg);
}

template <class S, class Field>
  requires RecordOf<S, TopDef>
void describe(S& top, Field&& field) {
  field("type", top.type);
  // Read after 'type' and 'motion', so a reader knows which keys apply when it gets here.
  const bool prescribed = top.type == TopType::Prescribed;
  constexpr std::string_view kBuoyTop = "a 'buoy' top moves freely; the motion keys are for 'type: prescribed'";
  const auto forMotion = [&](bool applies, std::string_view why) {
    if (!prescribed) return Need{Need::NotUsed, kBuoyTop};
    return applies ? kOptional : Need{Need::NotUsed, why};
  };
  field("motion", top.motion, prescribed ? kOptional : Need{Need::NotUsed, kBuoyTop});
  const TopMotionType motion = top.motion;
  const bool table = motion == TopMotionType::Table;
  const bool sinusoid = motion == TopMotionType::Sinusoid;
  constexpr std::string_view kTableMean = "a 'table' motion takes its positions from its file";
  field("mean_x_m", top.mean_x_m, forMotion(!table, kTableMean));
  field("mean_y_m", top.mean_y_m, forMotion(!table, kTableMean));
  field("mean_z_m", top.mean_z_m, forMotion(!table, kTableMean));
  constexpr std::string_view kAxes = "x, y and z are the axes of a 'sinusoid' motion";
  field("x", top.x, forMotion(sinusoid, kAxes));
  field("y", top.y, forMotion(sinusoid, kAxes));
  field("z", top.z, forMotion(sinusoid, kAxes));
  field("file", top.file, prescribed && table ? kRequired : forMotion(false, "file is for 'motion: table'"));
  field("ramp_s", top.ramp_s,
        forMotion(motion != TopMotionType::AiryParticle,
                  "an 'airy_particle' top follows the water, ramped in with the waves (waves.ramp_s)"));
}

template <class S, class Field>
  requires RecordOf<S, SegmentDef>
void describe(S& segment, Field&& field) {
  field("name", segment.name);
  field("type", SegmentTypeRef<S>{segment}, kRequired);
  // Read after 'type', so a reader has already set the law when it gets here.
  const bool linear = segment.law == TensionLaw::Linear;
  field("length_m", segment.length_m, kRequired);
  field("diameter_m", segment.diameter_m);
  field("mass_per_length_kg_m", segment.mass_per_length_kg_m);
  field("specific_gravity", segment.specific_gravity);
  field("breaking_strength_N", segment.breaking_strength_N,
        linear ? Need{Need::NoDefault, "a chain or wire segment's breaking strength has no default"} : kOptional);
  field("proof_load_N", segment.proof_load_N);
  field("axial_stiffness_N", segment.axial_stiffness_N,
        linear ? kRequired
               : Need{Need::NotUsed, "EA is for chain and wire segments; a synthetic rope's "
                                     "stiffness follows from breaking_strength_N"});
  field("drag_model", segment.drag_model);
  const bool morison = segment.drag_model == DragModel::Morison;
  constexpr std::string_view kMorisonOnly = "it is a coefficient of 'drag_model: morison'";
  field("drag_normal", segment.drag_normal);
  field("drag_axial", segment.drag_axial, morison ? kOptional : Need{Need::NotUsed, kMorisonOnly});
  field("added_mass", segment.added_mass,
        morison ? Need{Need::NotUsed, "a 'morison' segment takes added_mass_normal and added_mass_axial"}
                : kOptional);
  field("added_mass_normal", segment.added_mass_normal, morison ? kOptional : Need{Need::NotUsed, kMorisonOnly});
  field("added_mass_axial", segment.added_mass_axial, morison ? kOptional : Need{Need::NotUsed, kMorisonOnly});
  field("damping_Ns", segment.damping_Ns);
  field("damping_acts", segment.damping_acts);
  field("tn_curve", segment.tn_curve);
}

template <class S, class Field>
  requires RecordOf<S, TnCurveDef>
void describe(S& curve, Field&& field) {
  field(TnCurveDef::kWordKey, curve.standard);
  // Read after 'standard', so a reader knows whether M and K are the file's to give.
  constexpr std::string_view kNamed = "a standard curve has its own M and K; give either its name or M and K";
  const Need own = curve.standard.empty() ? kRequired : Need{Need::NotUsed, kNamed};
  field("M", curve.slope_M, own);
  field("K", curve.constant_K, own);
}

template <class S, class Field>
  requires RecordOf<S, ClumpDef>
void describe(S& clump, Field&& field) {
  field("at_m", clump.at_m, kRequired);
  field("mass_kg", clump.mass_kg, kRequired);
  field("specific_gravity", clump.specific_gravity);
  field("drag", clump.drag);
  field("area_m2", clump.area_m2);
}

template <class S, class Field>
  requires RecordOf<S, LineDef>
void describe(S& line, Field&& field) {
  field("elements", line.elements);
  field("segments", line.segments, kRequired);
  field("clumps", line.clumps);
}

template <class S, class Field>
  requires RecordOf<S, IntegratorDef>
void describe(S& integrator, Field&& field) {
  field("method", integrator.method);
  // Read after 'method', so a reader knows which keys apply when it gets here.
  const bool fixedStep = integrator.method == IntegratorMethod::GeneralizedAlpha;
  constexpr std::string_view kAlphaOnly = "it is a setting of 'method: generalized_alpha'";
  field("rtol", integrator.rtol);
  field("atol", integrator.atol);
  field("max_step_s", integrator.max_step_s,
        fixedStep ? Need{Need::NotUsed, "a generalized_alpha run takes steps of step_s"} : kOptional);
  field("min_step_s", integrator.min_step_s);
  field("step_s", integrator.step_s, fixedStep ? kOptional : Need{Need::NotUsed, kAlphaOnly});
  field("rho_infinity", integrator.rho_infinity, fixedStep ? kOptional : Need{Need::NotUsed, kAlphaOnly});
}

template <class S, class Field>
  requires RecordOf<S, SimulationDef>
void describe(S& simulation, Field&& field) {
  field("duration_s", simulation.duration_s);
  field("output_dt_s", simulation.output_dt_s);
  field("analysis_start_s", simulation.analysis_start_s);
  field("element_tensions", simulation.element_tensions);
  field("integrator", simulation.integrator);
}

// The model's sections, which sit at the top level of a scene file, beside the run's.
template <class S, class Field>
  requires RecordOf<S, ModelDef>
void describe(S& model, Field&& field) {
  field("water", model.water);
  field("waves", model.waves);
  field("current", model.current);
  field("wind", model.wind);
  field("seabed", model.seabed);
  field("anchor", model.anchor);
  field("top", model.top);
  field("buoy", model.buoy,
        model.top.type == TopType::Prescribed
            ? Need{Need::NotUsed, "a prescribed top (top.type: prescribed) has no buoy"}
            : kOptional);
  field("line", model.line, kRequired);
}

// The run's section, beside the model's.
inline constexpr std::string_view kSimulationKey = "simulation";

// --- What kind of thing a member is, for the code that walks the tables.

struct IgnoreFields {
  template <class T>
  void operator()(std::string_view, T&&, Need = kOptional) const {}
};

template <class T>
concept SceneRecord = requires(T& record) { describe(record, IgnoreFields{}); };

// A key that may be absent with no default (std::optional): readers fill it when written,
// writers leave it out when it is not.
template <class T>
struct IsOptionalMember : std::false_type {};
template <class T>
struct IsOptionalMember<std::optional<T>> : std::true_type {};
template <class T>
concept OptionalMember = IsOptionalMember<std::remove_cvref_t<T>>::value;

// A record that may also be written as one word, which sets its key Record::kWordKey
// (`tn_curve: studless_chain` for `tn_curve: {standard: studless_chain}`).
template <class T>
concept WordRecord = requires { T::kWordKey; };

template <class T>
struct IsRecordList : std::false_type {};
template <class Record>
struct IsRecordList<std::vector<Record>> : std::bool_constant<SceneRecord<Record>> {};
template <class T>
concept SceneList = IsRecordList<std::remove_const_t<T>>::value;

// The keys a record accepts, in table order.
template <SceneRecord Record>
std::vector<std::string_view> keysOf() {
  Record record{};
  std::vector<std::string_view> keys;
  describe(record, [&keys](std::string_view key, auto&&, Need = kOptional) { keys.push_back(key); });
  return keys;
}

}  // namespace buoysim
