# One Qt Test executable per unit; every test sees the build tree's data directory and the shared
# test headers in model/ (bundled presets and examples, machine-test helpers).
function(lpg_add_test name source)
    cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} Qt6::Test)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/model)
    target_compile_definitions(${name} PRIVATE
        LPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        LPG_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
        LPG_BINARY_DIR="${CMAKE_BINARY_DIR}"
        LPG_VERSION="${PROJECT_VERSION}")
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    lpg_set_warnings(${name})
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LPG_DATA_DIR=${LPG_BUILD_DATA_DIR}"
        TIMEOUT 300)
endfunction()

set(LPG_MODEL_TESTS
    json
    motionprofile
    scheduler
    validation
    listing
    tasktsv
    mechanics
    energy
    scaling
    reports
    tractor
    forklift
    excavator
    wheelloader
    decimate
    parameterdocs
    profilequery
    machineparts
    powertrain
    nrtc
    powertrainjson
    variability
    fleet
    logcompare
    derive
)
foreach(t IN LISTS LPG_MODEL_TESTS)
    lpg_add_test(test_${t} model/test_${t}.cpp LIBS lpg::io)
endforeach()
# These run lpg-cli.
add_dependencies(test_scaling lpg-cli)
add_dependencies(test_reports lpg-cli)

# lpg-cli end to end: runs the built binary (LPG_BINARY_DIR/bin/lpg-cli) with QProcess.
lpg_add_test(test_cli cli/test_cli.cpp)
add_dependencies(test_cli lpg-cli)
target_compile_definitions(test_cli PRIVATE LPG_VERSION_STRING="${PROJECT_VERSION}")

# lpg-cli's powertrain outputs (powertrain.md §6): summary block, Sankey, NRTC, CSV channels.
lpg_add_test(test_cli_powertrain cli/test_cli_powertrain.cpp)
add_dependencies(test_cli_powertrain lpg-cli)

# lpg-cli ensemble and merge (variability.md §4).
lpg_add_test(test_cli_ensemble cli/test_cli_ensemble.cpp)
add_dependencies(test_cli_ensemble lpg-cli)

# lpg-cli fleet (fleet.md §3): summary JSON, hourly CSV (read back by pandas), exit codes.
lpg_add_test(test_cli_fleet cli/test_cli_fleet.cpp)
add_dependencies(test_cli_fleet lpg-cli)

# lpg-cli compare (measurements.md §2, §4): the bundled synthetic log, summary JSON, CSV, exit codes.
lpg_add_test(test_cli_compare cli/test_cli_compare.cpp)
add_dependencies(test_cli_compare lpg-cli)

# Widget tests: real widgets on the offscreen platform (QT_QPA_PLATFORM=offscreen above).
if(LPG_BUILD_GUI)
    set(LPG_UI_TESTS
        autosave
        chartlayout
        chartpanel
        ensemblepanel
        fleetwindow
        german
        machineeditor
        mainwindow
        plandocument
        plantablemodel
        plansettings
        poseview
        powertrainpanel
        reportpdf
        sankey
        summarypanel
        taskclipboard
        taskparameters
        taskselector
        timewindow
    )
    foreach(t IN LISTS LPG_UI_TESTS)
        lpg_add_test(test_ui_${t} ui/test_${t}.cpp LIBS lpg::ui)
        target_include_directories(test_ui_${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/ui)
        lpg_qt_defines(test_ui_${t})
    endforeach()
    # The chart test clicks legend markers and parses the SVG export.
    target_link_libraries(test_ui_chartpanel PRIVATE Qt6::Charts Qt6::Svg)
    # The main window's round trip and CSV export compare with lpg-cli's output.
    add_dependencies(test_ui_mainwindow lpg-cli)
endif()

# The bad-input corpus: exit code, message, no output file, CPU time and memory of lpg-cli.
lpg_add_test(test_badinput cli/test_badinput.cpp)
add_dependencies(test_badinput lpg-cli)

# Safe files: SIGKILL during a large CSV export leaves the previous file or the complete new one.
lpg_add_test(test_safesave cli/test_safesave.cpp)
add_dependencies(test_safesave lpg-cli)

# Packaging: desktop file and AppStream validate; the .deb builds, unpacks and runs.
add_test(NAME test_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packaging/test_package.sh
         ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(test_package PROPERTIES TIMEOUT 600 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# docs/cluster.md on a real one-node Slurm (installs slurm-wlm and munge if missing; skipped, exit 77,
# where the daemons cannot run, after the same shard/merge equality without Slurm). Once, not in the
# sanitizer build: the shards under ASan/UBSan are test_cli_ensemble's.
if(NOT LPG_SANITIZE)
    add_test(NAME test_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/test_slurm.sh
             $<TARGET_FILE:lpg-cli> ${LPG_BUILD_DATA_DIR})
    set_tests_properties(test_slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
                         ENVIRONMENT "LPG_DATA_DIR=${LPG_BUILD_DATA_DIR}")
endif()

# Formatting: the sources are clang-format clean (skipped where clang-format is missing).
find_program(LPG_CLANG_FORMAT NAMES clang-format clang-format-14)
if(LPG_CLANG_FORMAT)
    add_test(NAME test_format
        COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${LPG_CLANG_FORMAT} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                -P ${CMAKE_CURRENT_SOURCE_DIR}/format/check_format.cmake)
endif()
