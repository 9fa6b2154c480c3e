file(GLOB GRANFLUX_CLOSURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/closures/*.cpp)
add_library(granflux_continuum
  pair_correlation.cpp equation_of_state.cpp closure.cpp closure_registry.cpp ${GRANFLUX_CLOSURE_SOURCES}
  energy_balance.cpp banded_newton.cpp solution.cpp collocation_solver.cpp shooting_solver.cpp
  steady_solver.cpp steady_solution.cpp solution_record.cpp diagnostics.cpp array_closure.cpp learnt_model.cpp)
target_link_libraries(granflux_continuum PUBLIC granflux_core Eigen3::Eigen
  SUNDIALS::kinsol_shared SUNDIALS::cvode_shared SUNDIALS::sunmatrixband_shared SUNDIALS::sunlinsolband_shared
  SUNDIALS::sunnonlinsolfixedpoint_shared SUNDIALS::nvecserial_shared)
