file(GLOB GRANFLUX_RUN_OBSERVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/observers/*.cpp)
add_library(granflux_coupling run_setup.cpp run_observer.cpp ${GRANFLUX_RUN_OBSERVER_SOURCES} run_file.cpp observables_file.cpp simulation_run.cpp simulation_result.cpp
                              theory_stripes.cpp compare.cpp transport_fit.cpp bc_optimise.cpp bc_families.cpp drive_design.cpp
                              closure_ranking.cpp comparison_record.cpp snapshot_file.cpp sweep.cpp sweep_point.cpp
                              sweep_ranks.cpp measured_boundary.cpp local_flux.cpp local_eos.cpp stripe_samples.cpp chi2_test.cpp
                              workflows.cpp run_fit.cpp)
find_package(GSL REQUIRED)
target_link_libraries(granflux_coupling PUBLIC granflux_continuum granflux_particles GSL::gsl PRIVATE tomlplusplus::tomlplusplus)
if(GRANFLUX_MPI)  # sweeps over MPI ranks (sweep_ranks.cpp); a plain run never initialises MPI
  find_package(MPI REQUIRED COMPONENTS C)
  target_link_libraries(granflux_coupling PRIVATE MPI::MPI_C)
  target_compile_definitions(granflux_coupling PRIVATE GRANFLUX_MPI)
endif()
