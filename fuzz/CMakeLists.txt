# Fuzz targets. With LPG_FUZZ (clang, the "fuzz" preset) they are libFuzzer programs; otherwise
# they are built with a replay main (replay_main.cpp) and CTest runs them over the seed and
# regression corpora and seeded mutations of those.
set(LPG_FUZZ_MUTATIONS 3000 CACHE STRING "Mutated inputs per fuzz target in test_fuzz_*")
set(LPG_FUZZ_TARGETS fuzz_plan fuzz_listing fuzz_fleet fuzz_logreader)
foreach(t IN LISTS LPG_FUZZ_TARGETS)
    if(LPG_FUZZ)
        add_executable(${t} ${t}.cpp fuzzcommon.h)
        target_compile_options(${t} PRIVATE -fsanitize=fuzzer)
        target_link_options(${t} PRIVATE -fsanitize=fuzzer)
    else()
        add_executable(${t} ${t}.cpp fuzzcommon.h replay_main.cpp)
    endif()
    target_link_libraries(${t} PRIVATE lpg::io)
    lpg_set_warnings(${t})
    if(LPG_BUILD_TESTS AND NOT LPG_FUZZ)
        # test_fuzz_plan, test_fuzz_listing, test_fuzz_fleet, test_fuzz_logreader: the fuzz
        # smoke of the test suite. Every seed and regression input, then LPG_FUZZ_MUTATIONS
        # seeded mutations of them (a few seconds).
        string(REPLACE "fuzz_" "" corpus ${t})
        add_test(NAME test_fuzz_${corpus}
                 COMMAND ${t} --mutations ${LPG_FUZZ_MUTATIONS} --seed 1
                         ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus}
                         ${CMAKE_CURRENT_SOURCE_DIR}/regression/${corpus}
                 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
        set_tests_properties(test_fuzz_${corpus} PROPERTIES
            ENVIRONMENT "LPG_DATA_DIR=${LPG_BUILD_DATA_DIR}" TIMEOUT 300)
    endif()
endforeach()
