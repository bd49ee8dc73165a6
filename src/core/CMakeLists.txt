# The simulation core: physics, statics, integrators. No GL, no YAML, no plotting.
add_library(buoysim_core STATIC
  model_def.cpp
  model.cpp
  ocean.cpp
  wave_spectrum.cpp
  wave_components.cpp
  irregular_sea.cpp
  sea_kernel.cpp
  sea_knots.cpp
  vector_exp.cpp
  vector_trig.cpp
  current_profile.cpp
  state.cpp
  tension_law.cpp
  loading_functions.cpp
  kinematics.cpp
  drag.cpp
  buoy_forces.cpp
  dynamics.cpp
  statics.cpp
  statics_shooting.cpp
  static_coordinates.cpp
  statics_validity.cpp
  simulation.cpp
  ode.cpp
  integrator_factory.cpp
  explicit_rk.cpp
  cvode_bdf.cpp
  kinematic_block_solver.cpp
  kinematic_matrix.cpp
  kinematic_sunmatrix.cpp
  difference_jacobian.cpp
  serial_vector_operations.cpp
  jacobian.cpp
  top_motion.cpp
  morison_drag.cpp
  node_inertia.cpp
)
target_include_directories(buoysim_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(buoysim_core PUBLIC Eigen3::Eigen fmt::fmt PRIVATE buoysim_options Boost::headers PkgConfig::FFTW3
                      SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
                      SUNDIALS::sunmatrixband_shared SUNDIALS::sunlinsolband_shared
                      SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)
# The clones of the sea kernels and of the vector sines for AVX-512 and AVX2 must round as the
# baseline does: no fused multiply-adds (instruction_clones.hpp).
set_source_files_properties(sea_kernel.cpp sea_knots.cpp vector_exp.cpp vector_trig.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
