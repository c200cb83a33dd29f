# Fuzz targets. With LPG_FUZZ (clang, the "fuzz" preset) they are libFuzzer programs; otherwise
# they are built with a replay main and CTest runs them over the seed and regression corpora.
set(LPG_FUZZ_TARGETS fuzz_plan fuzz_listing)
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
        string(REPLACE "fuzz_" "" corpus ${t})
        add_test(NAME ${t}_regression
                 COMMAND ${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus} ${CMAKE_CURRENT_SOURCE_DIR}/regression/${corpus})
        set_tests_properties(${t}_regression PROPERTIES
            ENVIRONMENT "LPG_DATA_DIR=${LPG_BUILD_DATA_DIR}" TIMEOUT 300)
    endif()
endforeach()
