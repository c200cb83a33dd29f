cmake_minimum_required(VERSION 3.25)

project(LPG
    VERSION 0.1.0
    DESCRIPTION "Load Profile Generator for non-road mobile machinery"
    HOMEPAGE_URL "https://example.org/lpg"
    LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(LPG_WERROR "Treat compiler warnings as errors" OFF)
option(LPG_BUILD_GUI "Build the Qt Widgets application (lpg)" ON)
option(LPG_BUILD_TESTS "Build the test suite" ON)
option(LPG_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(LPG_FUZZ "Build the fuzz targets as libFuzzer programs (clang)" OFF)
set(LPG_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")

if(LPG_SANITIZE)
    add_compile_options(-fsanitize=${LPG_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
    add_link_options(-fsanitize=${LPG_SANITIZE} -fno-sanitize-recover=all)
endif()
if(LPG_FUZZ)
    # Coverage feedback from the whole core, not only from the fuzz targets' own files: without
    # it libFuzzer mutates blind (the targets link -fsanitize=fuzzer themselves).
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)

# Executables of the build tree sit in bin/ next to share/lpg/, as after installation, so one
# lookup rule (<exe>/../share/lpg) finds presets and examples in both places.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(LPG_BUILD_DATA_DIR ${CMAKE_BINARY_DIR}/share/lpg)
set(LPG_INSTALL_DATA_DIR ${CMAKE_INSTALL_DATADIR}/lpg)

set(LPG_QT_COMPONENTS Core)
if(LPG_BUILD_GUI)
    list(APPEND LPG_QT_COMPONENTS Gui Widgets Charts Svg SvgWidgets Concurrent LinguistTools)
endif()
if(LPG_BUILD_TESTS)
    list(APPEND LPG_QT_COMPONENTS Test)
endif()
find_package(Qt6 6.4 REQUIRED COMPONENTS ${LPG_QT_COMPONENTS})
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
qt_standard_project_setup()

# Warnings for every LPG target; errors in the CI preset (LPG_WERROR).
function(lpg_set_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
    if(LPG_WERROR)
        target_compile_options(${target} PRIVATE -Werror)
    endif()
endfunction()

# Strict string handling on targets that use Qt.
function(lpg_qt_defines target)
    target_compile_definitions(${target} PRIVATE
        QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII QT_NO_URL_CAST_FROM_STRING QT_NO_FOREACH
        QT_NO_CAST_FROM_BYTEARRAY)
endfunction()

add_subdirectory(model)
add_subdirectory(resources)
if(LPG_BUILD_GUI)
    add_subdirectory(ui)
endif()
add_subdirectory(app)
if(LPG_BUILD_TESTS)
    enable_testing()
endif()
if(LPG_BUILD_GUI)
    add_subdirectory(translations)
endif()
if(LPG_BUILD_TESTS)
    add_subdirectory(tests)
endif()
if(LPG_BUILD_BENCH)
    add_subdirectory(bench)
endif()
if(LPG_BUILD_TESTS OR LPG_FUZZ)
    add_subdirectory(fuzz)
endif()
add_subdirectory(packaging)
