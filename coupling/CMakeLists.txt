add_library(granflux_coupling run_setup.cpp run_data.cpp theory_stripes.cpp compare.cpp transport_fit.cpp
                              bc_optimise.cpp drive_design.cpp sweep.cpp)
find_package(GSL REQUIRED)
target_link_libraries(granflux_coupling PUBLIC granflux_continuum granflux_particles GSL::gsl PRIVATE tomlplusplus::tomlplusplus)
