# Entry points: lpg-cli (headless; links only the core) and the lpg GUI (only main.cpp; the
# application itself is the lpg::ui library).
add_executable(lpg-cli cli/main.cpp cli/common.h cli/ensemblecommands.cpp
    cli/fleetcommand.cpp cli/measurecommands.cpp)
target_link_libraries(lpg-cli PRIVATE lpg::io)
target_compile_definitions(lpg-cli PRIVATE LPG_VERSION="${PROJECT_VERSION}")
lpg_set_warnings(lpg-cli)
install(TARGETS lpg-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(LPG_BUILD_GUI)
    qt_add_executable(lpg gui/main.cpp)
    target_link_libraries(lpg PRIVATE lpg::ui)
    target_compile_definitions(lpg PRIVATE LPG_VERSION="${PROJECT_VERSION}")
    lpg_set_warnings(lpg)
    lpg_qt_defines(lpg)
    install(TARGETS lpg RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
