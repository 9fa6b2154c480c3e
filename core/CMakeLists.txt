add_library(granflux_core scene.cpp h5file.cpp block_average.cpp)
target_include_directories(granflux_core PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated
                           ${HDF5_INCLUDE_DIRS})
target_link_libraries(granflux_core PUBLIC fmt::fmt ${HDF5_C_LIBRARIES} PRIVATE tomlplusplus::tomlplusplus)
