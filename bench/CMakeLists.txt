# Google Benchmark programs (built by default, not part of ctest).
find_package(benchmark REQUIRED)

add_executable(bench_schedule bench_schedule.cpp)
target_link_libraries(bench_schedule PRIVATE lpg::io benchmark::benchmark)
lpg_set_warnings(bench_schedule)

add_executable(bench_mechanics bench_mechanics.cpp)
target_link_libraries(bench_mechanics PRIVATE lpg::io benchmark::benchmark)
lpg_set_warnings(bench_mechanics)

add_executable(bench_decimate bench_decimate.cpp)
target_link_libraries(bench_decimate PRIVATE lpg::io benchmark::benchmark)
lpg_set_warnings(bench_decimate)

add_executable(bench_powertrain bench_powertrain.cpp)
target_link_libraries(bench_powertrain PRIVATE lpg::io benchmark::benchmark)
lpg_set_warnings(bench_powertrain)

add_executable(bench_ensemble bench_ensemble.cpp)
target_link_libraries(bench_ensemble PRIVATE lpg::io benchmark::benchmark)
lpg_set_warnings(bench_ensemble)

add_executable(bench_startup bench_startup.cpp)
target_link_libraries(bench_startup PRIVATE lpg::io benchmark::benchmark)
lpg_set_warnings(bench_startup)

add_executable(bench_fleet bench_fleet.cpp)
target_link_libraries(bench_fleet PRIVATE lpg::io benchmark::benchmark)
lpg_set_warnings(bench_fleet)

add_executable(bench_logcompare bench_logcompare.cpp)
target_link_libraries(bench_logcompare PRIVATE lpg::io benchmark::benchmark)
lpg_set_warnings(bench_logcompare)
