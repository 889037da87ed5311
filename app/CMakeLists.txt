# The executables; their command lines are parsed with CLI11 (app/cli.hpp).
add_executable(uwx uwx.cpp)
target_link_libraries(uwx PRIVATE uwx_core uwx_decomp CLI11::CLI11)
add_executable(uwx-rp uwx_rp.cpp)
target_link_libraries(uwx-rp PRIVATE uwx_core CLI11::CLI11)
add_executable(uwx-campaign uwx_campaign.cpp)
target_link_libraries(uwx-campaign PRIVATE uwx_core CLI11::CLI11)
include(GNUInstallDirs)
install(TARGETS uwx uwx-rp uwx-campaign RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/tools/plot_campaign.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/uwx/tools)
