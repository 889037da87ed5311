# The core library: every physics, numerics and I/O piece of uwx.
file(GLOB_RECURSE UWX_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(uwx_core STATIC ${UWX_LIB_SOURCES})
target_include_directories(uwx_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(uwx_core SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(uwx_core PUBLIC uwx_decomp MPI::MPI_CXX OpenMP::OpenMP_CXX Eigen3::Eigen yaml-cpp fmt::fmt
                                      ${HDF5_C_LIBRARIES})
target_compile_definitions(uwx_core PUBLIC ${HDF5_DEFINITIONS})
# `uwx-campaign collect` plots with tools/plot_campaign.py (or the installed copy).
target_compile_definitions(uwx_core PRIVATE UWX_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")

# core/version.cpp names the version and the git commit of the build: the header is regenerated
# at every build (not only at configure time), and rewritten only when they change.
set(UWX_BUILD_INFO ${CMAKE_CURRENT_BINARY_DIR}/generated/uwx_build_info.hpp)
add_custom_target(uwx_git_version
                  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${UWX_BUILD_INFO}
                          -DVERSION=${PROJECT_VERSION} -DGIT=${GIT_EXECUTABLE}
                          -P ${PROJECT_SOURCE_DIR}/cmake/git_version.cmake
                  BYPRODUCTS ${UWX_BUILD_INFO}
                  COMMENT "Reading the git commit of the source tree"
                  VERBATIM)
add_dependencies(uwx_core uwx_git_version)
target_include_directories(uwx_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
