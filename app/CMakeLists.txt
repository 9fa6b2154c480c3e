file(GLOB GRANFLUX_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(granflux main.cpp interrupt.cpp plot_script.cpp ${GRANFLUX_COMMAND_SOURCES})
target_include_directories(granflux PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(granflux PRIVATE granflux_coupling CLI11::CLI11 nlohmann_json::nlohmann_json)
