# Entry points: lpg-cli (headless; links only the core) and, later, the lpg GUI.
add_executable(lpg-cli cli/main.cpp)
target_link_libraries(lpg-cli PRIVATE lpg::io)
target_compile_definitions(lpg-cli PRIVATE LPG_VERSION="${PROJECT_VERSION}")
lpg_set_warnings(lpg-cli)
install(TARGETS lpg-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
