add_executable(granflux main.cpp cmd_solve.cpp cmd_closures.cpp cmd_simulate.cpp observables_output.cpp cmd_compare.cpp cmd_fit.cpp
                        cmd_optimise_bc.cpp)
target_compile_definitions(granflux PRIVATE GRANFLUX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(granflux PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(granflux PRIVATE granflux_coupling CLI11::CLI11 nlohmann_json::nlohmann_json)
