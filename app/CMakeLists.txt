add_executable(granflux main.cpp cmd_solve.cpp cmd_closures.cpp cmd_simulate.cpp observables_output.cpp)
target_include_directories(granflux PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(granflux PRIVATE granflux_continuum granflux_particles CLI11::CLI11 nlohmann_json::nlohmann_json)
