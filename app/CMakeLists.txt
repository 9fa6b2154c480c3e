add_executable(granflux main.cpp interrupt.cpp plot_script.cpp cmd_solve.cpp cmd_closures.cpp cmd_simulate.cpp
                        cmd_compare.cpp cmd_fit.cpp cmd_optimise_bc.cpp cmd_design.cpp cmd_sweep.cpp sweep_ranks.cpp)
target_include_directories(granflux PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(granflux PRIVATE granflux_coupling CLI11::CLI11 nlohmann_json::nlohmann_json)
if(GRANFLUX_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  target_link_libraries(granflux PRIVATE MPI::MPI_C)
  target_compile_definitions(granflux PRIVATE GRANFLUX_MPI)
endif()
