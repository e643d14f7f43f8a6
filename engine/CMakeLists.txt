# The propulsion engine: plain C++20 + Eigen + protobuf (for CaseSpec only).
# No gRPC, no SQLite here (docs/architecture.md: layers point one way).
#
# One static library per module, seaprop_<module>, with its sources listed
# and its dependencies declared (cmake/engine_module.cmake). A module may
# include only its own headers and those of the modules it declares; the
# build checks that before compiling it, and a dependency cycle between
# modules fails at configure time.
find_package(nlohmann_json REQUIRED)
include(${CMAKE_SOURCE_DIR}/cmake/engine_module.cmake)

# The build's version from `git describe`, refreshed at every build
# (engine/common/version.h; the physics version is a constant there).
set(build_version_header ${CMAKE_BINARY_DIR}/generated/seaprop_build_version.h)
add_custom_target(seaprop_build_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${build_version_header}
          -DPROJECT_VERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/build_version.cmake
  BYPRODUCTS ${build_version_header}
  COMMENT "seaprop build version (git describe)"
  VERBATIM)

seaprop_engine_module(common
  SOURCES bracketed_root.cc file_reader.cc pchip.cc version.cc
  LINKS Eigen3::Eigen)
add_dependencies(seaprop_common seaprop_build_version)
target_include_directories(seaprop_common PRIVATE ${CMAKE_BINARY_DIR}/generated)

seaprop_engine_module(analysis
  SOURCES fft.cc harmonic_series.cc harmonics.cc record_statistics.cc savitzky_golay.cc verification.cc
          uniform_resample.cc wave_reflection.cc welch_psd.cc zero_crossing.cc
  DEPENDS common)

seaprop_engine_module(case
  SOURCES case_loader.cc case_overrides.cc case_validation.cc case_validation_derived.cc case_validation_motions.cc field_path.cc
          field_value.cc model_names.cc rule_checker.cc
  DEPENDS common
  LINKS seaprop_case_proto protobuf::libprotobuf
  PRIVATE_LINKS yaml-cpp)

seaprop_engine_module(waves
  SOURCES dispersion.cc linear_wave_field.cc regular_wave.cc spectral_quadrature.cc wave_spectrum.cc
          wave_synthesis.cc
  DEPENDS common)

seaprop_engine_module(resistance
  SOURCES air_resistance.cc checks.cc holtrop_mennen.cc holtrop_propulsion.cc ittc.cc ittc57_resistance.cc
          prohaska_form_factor.cc resistance_table.cc
  DEPENDS common)

seaprop_engine_module(hull
  SOURCES analytic_shapes.cc hull_mesh.cc hydrostatics.cc lewis_section.cc offsets_table.cc parametric_hull.cc
          sections.cc stl_reader.cc
  DEPENDS common
  PRIVATE_LINKS ZLIB::ZLIB)

seaprop_engine_module(propeller
  SOURCES actuator_disk.cc blade_resolved_propeller.cc bseries_coefficients.cc bseries_open_water.cc
          builtin_models.cc goldstein_distribution.cc open_water_curve.cc open_water_table.cc
          pitching_disk_orbital_mean.cc propeller_inflow.cc propeller_model.cc speed_governor.cc wake_field.cc wake_wave_velocity.cc
          hull_boundary_layer_wake.cc
  DEPENDS common hull waves
  LINKS seaprop_case_proto)

seaprop_engine_module(seakeeping
  SOURCES added_resistance.cc case_hull_surface.cc complex_exponential_integral.cc frank_close_fit.cc
          frank_close_fit_linear_system.cc frequency_domain_analysis.cc lewis_section.cc pulsating_source.cc
          ship_response.cc
          strip_sections.cc strip_theory.cc
  DEPENDS common hull waves
  LINKS seaprop_case_proto)

seaprop_engine_module(summary
  SOURCES motion_summary.cc propulsive_factors.cc run_summary.cc surge_summary.cc
  DEPENDS analysis common propeller seakeeping waves
  LINKS nlohmann_json::nlohmann_json)

seaprop_engine_module(io
  SOURCES series_csv.cc
  DEPENDS common summary)

seaprop_engine_module(simulation
  SOURCES builtin_simulation.cc builtin_simulation_checkpoint.cc builtin_simulation_summary.cc case_model.cc
          case_model_motions.cc case_model_propeller.cc case_model_ship.cc ship_response_cache.cc superposed_motions.cc
          surge_balance.cc
  DEPENDS case common io propeller resistance seakeeping summary waves)

# The openfoam backend: the CFD case of a CaseSpec, running it, its summary
# (docs/openfoam_backend.md). Needs no OpenFOAM to build or to unit-test.
seaprop_engine_module(openfoam
  SOURCES disk_output.cc openfoam_case_plan.cc openfoam_case_state.cc openfoam_dictionaries.cc openfoam_runner.cc
          openfoam_summary.cc
          below_waves_dictionaries.cc below_waves_plan.cc below_waves_summary.cc wave_tank_dictionaries.cc
          wave_tank_plan.cc wave_tank_summary.cc
  DEPENDS analysis common propeller simulation summary waves
  LINKS nlohmann_json::nlohmann_json)

# Everything a program that runs cases needs (the server, worker and CLI).
add_library(seaprop_engine INTERFACE)
target_link_libraries(seaprop_engine INTERFACE
  seaprop_common seaprop_analysis seaprop_case seaprop_waves seaprop_resistance seaprop_hull
  seaprop_propeller seaprop_seakeeping seaprop_summary seaprop_io seaprop_simulation)

# The validation report (`seaprop report`): its own library, linked by the
# CLI and the report test only, not by the server or the worker.
seaprop_engine_module(report
  SOURCES case_runner.cc dtc_sections.cc dtc_trends.cc openfoam_section.cc report_internal.cc report_markdown.cc
          teu_sections.cc validation_report.cc verification_section.cc
  DEPENDS analysis case common simulation summary
  LINKS nlohmann_json::nlohmann_json)
