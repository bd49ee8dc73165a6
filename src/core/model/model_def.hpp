// Plain parameter structs ("defs") for the physical model, in SI units.
// Defaults are the project's choices for the paper's system (MODEL.md, parameter table).
// A def is only data: it is checked by validateModelDef() (model_validation.hpp) and turned
// into a Model once. The words of its enums are in model_names.hpp.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/model_names.hpp"
#include "core/solver/integrator_def.hpp"
#include "core/vec3.hpp"

namespace buoysim {

struct WaterDef {
  double depth_m = 60.0;          // h: seabed at Z = h (Z positive down)
  double density_kg_m3 = 1025.0;  // rho_sw
  double gravity_m_s2 = 9.81;     // g
};

// airy: one regular wave (eq. 31-32); the others are irregular seas, sums of Airy
// components (MODEL.md "Irregular seas").
enum class WaveType { None, Airy, Jonswap, Spectrum, Record };

// The kinematics of an irregular sea above the mean level and under crests.
enum class WaveKinematics {
  Wheeler,  // evaluated at Z' = h (Z + eta) / (h + eta): the instantaneous surface maps to Z' = 0
  Clamp     // evaluated at max(Z, 0), the regular wave's rule
};

// A user spectrum S(f) read from a table (frequencies strictly increasing, densities >= 0),
// linear between rows and zero outside them.
struct SpectrumTableDef {
  std::vector<double> frequency_Hz;
  std::vector<double> density_m2_Hz;
};

// A measured surface elevation eta(t) at X = Y = 0, sampled at a constant step.
struct ElevationRecordDef {
  std::vector<double> time_s;
  std::vector<double> elevation_m;
};

struct WaveDef {
  WaveType type = WaveType::Airy;
  double height_m = 1.0;  // airy: H, crest to trough (the paper's "significant wave height"); jonswap: H_s
  double period_s = 10.0; // airy: T_w; jonswap: the peak period T_p
  double peak_enhancement = 3.3;  // jonswap: gamma (1 = Pierson-Moskowitz)
  std::string file;       // spectrum, record: the table's CSV file, relative to the scene file
  double ramp_s = 20.0;   // amplitude ramped in as 1/2 (1 - cos(pi t / ramp)) for t < ramp; 0 = none
  double direction_deg = 0.0;  // theta_w (irregular: the mean direction): the waves travel TOWARDS it
  double spreading = 0.0;      // s of D(theta) ~ cos^{2s}((theta - theta_m) / 2); 0 = long-crested
  int components = 200;        // jonswap, spectrum: N
  double frequency_min_Hz = 0.0;  // band of the components; 0 = automatic (the band holding 99.5 % of m0)
  double frequency_max_Hz = 0.0;
  int seed = 1;                   // jonswap, spectrum: the sea's random draws (mt19937_64)
  WaveKinematics kinematics = WaveKinematics::Wheeler;  // irregular seas only; airy uses max(Z, 0)
  bool kinematics_grid = false;  // irregular: interpolate the line's kinematics from knots near
                                 // each node (sea_knots.hpp) instead of summing them exactly
  bool on_line = true;  // false: the line sees the current only (MoorDyn's "no wave kinematics");
                        // the surface, the buoy and an airy_particle top still follow the waves
  // Read from `file` by the scene loader (not scene keys of their own).
  SpectrumTableDef spectrum;
  ElevationRecordDef record;
};

// Whether the def asks for any waves: a sea type and a height (for an irregular sea, H_s).
inline bool hasWaves(const WaveDef& waves) { return waves.type != WaveType::None && waves.height_m > 0.0; }

enum class CurrentProfileType {
  Uniform,  // speed_m_s towards direction_deg at every depth (the paper's current, eq. 21)
  Power,    // U(Z) = speed_m_s ((h - Z) / h)^(1 / power_exponent): speed_m_s at the surface
  Table     // rows of (depth, speed, direction), linear in depth, constant beyond the ends
};

// The wind over the sea (issue 21): it loads a spar's dry strips and superstructure.
enum class WindProfileType {
  Uniform,  // speed_m_s at every height above the mean surface
  Power     // U(z) = speed_m_s (z / reference_height_m)^power_exponent, z the height above the mean surface
};

struct WindDef {
  double speed_m_s = 0.0;               // at reference_height_m; 0 = no wind
  double direction_deg = 0.0;           // where the air goes TO, from +X towards +Y (as the current)
  double reference_height_m = 10.0;     // the meteorological standard height
  WindProfileType profile = WindProfileType::Uniform;
  double power_exponent = 0.12;         // over open sea (DNV-RP-C205 3.2.2: 0.12; API RP 2A: 1/8)
  double air_density_kg_m3 = 1.225;     // ISA at sea level
};

// One row of a tabulated current profile.
struct CurrentRowDef {
  double depth_m = 0.0;        // Z, positive down from the mean surface
  double speed_m_s = 0.0;      // >= 0
  double direction_deg = 0.0;  // where the water goes TO, from +X towards +Y
};

struct CurrentDef {
  CurrentProfileType profile = CurrentProfileType::Uniform;
  double speed_m_s = 0.30;     // Uniform: everywhere; Power: at the surface
  double direction_deg = 0.0;  // theta_c (Uniform, Power): the water flows TOWARDS it
  double power_exponent = 7.0; // p of the power law (tidal channels: 7)
  std::vector<CurrentRowDef> table;  // Table: depths increasing from 0 to h
};

// The seabed's normal contact, on every node below Z = h (eq. 29, generalised). Its stiffness is
// given one of two ways: the paper's spring per node (stiffness_N_m), or a pressure per metre of
// penetration on the node's contact area d x its share of line length (stiffness_Pa_m, MoorDyn's
// kBot), which does not change with the element count. Damping acts only while a node penetrates
// and only against its velocity into the bed.
struct SeabedDef {
  double stiffness_Pa_m = 0.0;   // k per unit contact area (Pa/m); 0 = not given: the per-node spring
  double stiffness_N_m = 1.0e5;  // K_F, vertical spring per node below Z = h (eq. 29)
  double damping_ratio = 0.0;    // zeta: c = 2 zeta sqrt(K M) of each node on its spring; 0 = none
  double damping_Pa_s_m = 0.0;   // c per unit contact area (Pa s/m, MoorDyn's cBot); per-area beds only
  double friction = 0.0;         // mu, Coulomb friction against the normal force; 0 = off
  double friction_velocity_m_s = 0.01;  // v_c: below it the friction grows linearly with speed
};

// The line's bottom end: fixed at (0, 0, h), or a sinker, a block lying on the seabed that the
// line can drag and lift (MODEL.md "Seabed and anchor"; issue 25).
enum class AnchorType { Fixed, Sinker };

struct AnchorDef {
  AnchorType type = AnchorType::Fixed;
  double mass_kg = 0.0;            // sinker: in air (required)
  double specific_gravity = 2.4;   // sinker: relative to the water (concrete 2.4, cast iron 7.2)
  double friction = 0.0;           // sinker: mu of its base on the bed (required)
  double footprint_m2 = 0.0;       // sinker: its base's area on the bed (a per-area seabed's contact area)
  double area_m2 = 0.0;            // sinker: frontal area for its drag 1/2 rho C_d A |V| V
  double drag = 1.2;               // sinker: C_d on area_m2
};

// The buoy's model (MODEL.md "The buoy as a rigid body"; issue 21): the paper's point, which
// translates and never tilts, or a spar, a rigid stack of coaxial cylinders with six degrees
// of freedom.
enum class BuoyModelType { Point, Spar };

// One cylinder of a spar, numbered from the keel up (Morison coefficients on its diameter).
struct CylinderDef {
  double length_m = 0.0;
  double diameter_m = 0.0;
  double drag_normal = 1.2;        // C_dn across the axis, on D per metre of strip
  double drag_axial = 1.0;         // C_da of the faces at its bottom (and of a step in diameter)
  double added_mass_normal = 1.0;  // C_an across the axis, on rho pi D^2 / 4 per metre
  double added_mass_axial = 1.0;   // C_aa of its bottom face, on rho D^3 / 6 (half a disk's)
};

// The dry windage above the hull (tower, day-mark, lantern), as one drag area.
struct SuperstructureDef {
  double area_m2 = 0.0;
  double drag = 1.0;
  double centre_m = 0.0;  // height of the centre of pressure above the keel
};

// The lantern: where it is, the half-angle about the horizontal its beam covers, and its rhythm.
struct LightDef {
  double height_m = 0.0;                 // above the keel
  double vertical_divergence_deg = 10.0;  // shows at the horizon while the tilt is at most this
  std::string character = "F";           // IALA notation, e.g. "Fl(2) 10s" (core/body/light_character.hpp); F = fixed
};

// The buoy: a vertical cylinder whose bottom is node 1 (eq. 25-28), or a spar (BuoyModelType).
struct BuoyDef {
  BuoyModelType model = BuoyModelType::Point;
  double mass_kg = 300.0;         // m_b
  double diameter_m = 1.0;        // D_b
  double height_m = 4.0;          // H_b: draft is clamped to [0, H_b]
  double drag_x = 1.2;            // C_X on the wetted side area D_b * s
  double drag_z = 1.2;            // C_Z on the waterplane area
  double added_mass_kg = 0.0;     // paper: none
  double mast_height_m = 1.5;     // above the cylinder top; drawing only
  // A spar's (model: spar); heights are along the axis above the keel.
  std::vector<CylinderDef> cylinders;
  double centre_of_mass_m = 0.0;
  double radius_of_gyration_m = 0.0;      // k_t: pitch and roll about the centre of mass
  double yaw_radius_of_gyration_m = 0.0;  // k_a: about the axis
  double padeye_m = 0.0;                  // where the line is shackled (may be 0, or below the keel on a bridle)
  double strip_length_m = 0.25;           // the longest strip the hull is cut into for its loads
  SuperstructureDef superstructure;
  LightDef light;
};

// What the line's top node is (MODEL.md "Node equation"; issue 13): the free buoy of the paper,
// or a point whose motion is given (a fairlead; MoorDyn's coupled point).
enum class TopType { Buoy, Prescribed };

enum class TopMotionType {
  Sinusoid,      // per axis: mean + amplitude sin(2 pi t / period + phase)
  AiryParticle,  // the path of the water particle of the scene's regular wave at the mean position
  Table          // rows of time and position (optionally velocity), cubic Hermite / Akima in time
};

// One axis of a sinusoidal top motion.
struct AxisSinusoidDef {
  double amplitude_m = 0.0;
  double period_s = 10.0;
  double phase_deg = 0.0;  // x(t) = mean + amplitude sin(2 pi t / period + phase)
};

// A tabulated top track (read from TopDef::file by the scene loader): strictly increasing
// times; velocity_m_s empty or one per row.
struct TopTableDef {
  std::vector<double> time_s;
  std::vector<Vec3> position_m;    // X, Y, Z (Z down)
  std::vector<Vec3> velocity_m_s;  // optional
};

struct TopDef {
  TopType type = TopType::Buoy;
  TopMotionType motion = TopMotionType::Sinusoid;
  double mean_x_m = 0.0;           // sinusoid, airy_particle: the mean position p0 (the statics hold the top where its motion is at t = 0)
  double mean_y_m = 0.0;
  double mean_z_m = 0.0;           // Z positive down
  AxisSinusoidDef x, y, z;         // sinusoid
  std::string file;                // table: the CSV, relative to the scene file
  double ramp_s = 20.0;            // sinusoid, table: motion ramped in as 1/2 (1 - cos(pi t / ramp)); 0 = none
  TopTableDef table;               // table: read from `file`
};

enum class TensionLaw {
  Linear,    // chain and wire: T = EA * strain for strain > 0 (eq. 3)
  Synthetic  // fibre rope: virgin curve, elastic reload line, hysteresis (eq. 4-10)
};

// The line's hydrodynamic loading per segment.
enum class DragModel {
  LoadingFunctions,  // the paper's Folb-Nelligan f_p, f_q on C_n (eq. 15-18); isotropic added mass C_a
  Morison            // MoorDyn / OrcaFlex: normal C_dn on d, axial C_dt on pi d; added mass C_an, C_at
};

// When a segment's internal damping T_D = C_D * strain rate (eq. 14) acts.
enum class DampingActs {
  WhileTaut,  // the paper's: only while the element is taut; a slack element carries nothing
  Always      // as MoorDyn's: at every strain, slack or taut (T = max(0, T_K + T_D) under both)
};

// A segment's fatigue curve (API RP 2SK 3rd ed., 2005: N R^M = K, R the tension range over the
// breaking strength): a standard curve by its name (the keys of analysis/tn_curve.hpp, e.g.
// "studless_chain", with the values documented there), or M and K given. A scene may write the
// name alone (`tn_curve: studless_chain`) or the mapping (`tn_curve: {M: 3, K: 316}`).
struct TnCurveDef {
  static constexpr std::string_view kWordKey = "standard";  // the key a lone word sets
  std::string standard;   // a standard curve's name; empty when M and K are given
  double slope_M = 0.0;   // M > 0 (required without a name)
  double constant_K = 0.0;  // K > 0 (required without a name)
};

// One segment of the line, listed from the buoy down to the anchor.
struct SegmentDef {
  std::string name;                     // optional, for reports
  TensionLaw law = TensionLaw::Synthetic;
  double length_m = 80.0;               // unstretched
  double diameter_m = 0.036;            // hydrodynamic diameter d
  double mass_per_length_kg_m = 0.60;   // in air
  double specific_gravity = 0.89;       // sigma_sw, relative to seawater (< 1 floats)
  // B_s, the minimum breaking load (MBL). Synthetic: its default sets the rope's stiffness
  // (eq. 4-10). Chain and wire: no default (their stiffness is EA); the value here is unread
  // unless the scene gives it, which the scene's origins record (the assessment's checks that
  // need it say so at the segment when it is missing).
  double breaking_strength_N = 1.0e5;
  std::optional<double> proof_load_N;   // the proof load of the component, when given (> 0)
  std::optional<TnCurveDef> tn_curve;   // the fatigue curve, when given
  double axial_stiffness_N = 0.0;       // EA (Linear only; required there)
  DragModel drag_model = DragModel::LoadingFunctions;
  double drag_normal = 1.5;             // C_n (eq. 15-18); Morison: C_dn, on the area d per unit length
  double drag_axial = 0.0;              // Morison: C_dt, on the area pi d per unit length
  double added_mass = 1.0;              // C_a, entrained water per unit displaced volume (loading functions)
  double added_mass_normal = 1.0;       // Morison: C_an (normal to the element)
  double added_mass_axial = 0.0;        // Morison: C_at (along the element)
  double damping_Ns = 1000.0;           // C_D, internal damping per unit strain rate (eq. 14)
  DampingActs damping_acts = DampingActs::WhileTaut;
  bool chain = false;                   // Linear only: the scene called it "chain", not "wire"
};

// A point mass on the node at arc length at_m from the buoy.
struct ClumpDef {
  double at_m = 22.0;            // arc length from the buoy (unstretched)
  double mass_kg = 54.0;
  double specific_gravity = 7.66;  // steel in seawater
  double drag = 1.0;             // C_d, quadratic drag 1/2 rho C_d A |V| V
  double area_m2 = 0.03;         // A
};

struct LineDef {
  int elements = 40;  // n: the line has n elements and n + 1 nodes
  std::vector<SegmentDef> segments;
  std::vector<ClumpDef> clumps;
};

struct ModelDef {
  WaterDef water;
  WaveDef waves;
  CurrentDef current;
  WindDef wind;
  SeabedDef seabed;
  AnchorDef anchor;
  BuoyDef buoy;
  TopDef top;
  LineDef line;
};

struct SimulationDef {
  double duration_s = 600.0;
  double output_dt_s = 0.1;        // samples (and frames) at exact multiples of this
  double analysis_start_s = 100.0; // statistics over [analysis_start_s, duration_s]
  bool element_tensions = false;   // also write every element's tension to timeseries.csv
  IntegratorDef integrator;
};

}  // namespace buoysim
