# The simulation core: physics, statics, integrators. No GL, no YAML, no plotting.
add_library(buoysim_core STATIC
  # model/: the defs, their names, validation and key paths; the built Model and State
  model/model_names.cpp
  model/model_validation.cpp
  model/validation_issues.cpp
  model/line_breakpoints.cpp
  model/model.cpp
  model/state.cpp
  model/top_motion.cpp
  # sea/: regular and irregular waves, the current, their kinematics (simd/: vector math)
  sea/ocean.cpp
  sea/sea_validation.cpp
  sea/wave_spectrum.cpp
  sea/wave_components.cpp
  sea/irregular_sea.cpp
  sea/sea_kernel.cpp
  sea/sea_knots.cpp
  sea/current_profile.cpp
  sea/wind.cpp
  sea/simd/vector_exp.cpp
  sea/simd/vector_trig.cpp
  # line/: the right-hand side's stages and their Jacobian
  line/tension_law.cpp
  line/loading_functions.cpp
  line/kinematics.cpp
  line/drag.cpp
  line/morison_drag.cpp
  line/buoy_forces.cpp
  line/seabed_contact.cpp
  line/sinker_contact.cpp
  line/node_inertia.cpp
  line/dynamics.cpp
  line/jacobian.cpp
  # body/: a spar buoy as a rigid body (its shape, pose, loads and equations of motion) and its lantern's rhythm
  body/spar_model.cpp
  body/spar_pose.cpp
  body/spar_water.cpp
  body/spar_loads.cpp
  body/spar_motion.cpp
  body/spar_jacobian.cpp
  body/spar_attitude.cpp
  body/spar_frame.cpp
  body/light_character.cpp
  # statics/: the static equilibrium and whether the line can carry it
  statics/statics.cpp
  statics/statics_shooting.cpp
  statics/static_coordinates.cpp
  statics/statics_validity.cpp
  # solver/: integrators of f(t, y); nothing of ropes
  solver/integrator_def.cpp
  solver/ode.cpp
  solver/integrator_factory.cpp
  solver/explicit_rk.cpp
  solver/cvode_bdf.cpp
  solver/generalized_alpha.cpp
  solver/kinematic_block_solver.cpp
  solver/kinematic_matrix.cpp
  solver/kinematic_sunmatrix.cpp
  solver/difference_jacobian.cpp
  solver/serial_vector_operations.cpp
  # the run: Model + integrator -> Frames
  simulation.cpp
)
target_include_directories(buoysim_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_core PUBLIC Eigen3::Eigen fmt::fmt PRIVATE buoysim_options Boost::headers PkgConfig::FFTW3
                      SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                      SUNDIALS::sunmatrixband_shared SUNDIALS::sunlinsolband_shared
                      SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
# The clones of the sea kernels and of the vector sines for AVX-512 and AVX2 must round as the
# baseline does: no fused multiply-adds (instruction_clones.hpp).
set_source_files_properties(sea/sea_kernel.cpp sea/sea_knots.cpp sea/simd/vector_exp.cpp sea/simd/vector_trig.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
# The error weights take one square root and one division per group at every step (12 % of a
# 165-element chain's run): without errno for sqrt (its argument, a sum of squares, is never
# negative) the loop vectorises, with the same correctly rounded results.
set_source_files_properties(solver/ode.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
