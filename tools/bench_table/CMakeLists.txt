# fg-bench-table: `make bench`'s table (docs/performance.md, The bench table). Included from
# tests/CMakeLists.txt because it runs the daemon with the test support code (mosquitto,
# processes, the INI builder); not installed. fg_bench_table_logic: the pure table, which
# tests/unit/bench_figures_test.cpp links.
add_library(fg_bench_table_logic STATIC bench_figures.cpp bench_report.cpp bench_report_host.cpp
            bench_details.cpp)
target_include_directories(fg_bench_table_logic PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fg_bench_table_logic PUBLIC fg_soak_logic fg_io nlohmann_json::nlohmann_json)

# The program and its smoke pass only where the benchmarks are built (not in the sanitizer
# trees, which build no benchmark either: docs/development.md).
if(NOT FG_BUILD_BENCHMARKS)
    return()
endif()
add_executable(fg-bench-table main.cpp machine_info.cpp encoder_run.cpp pty_controller.cpp
               daemon_run.cpp ${PROJECT_SOURCE_DIR}/tools/soak/soak_tower.cpp)
target_link_libraries(fg-bench-table PRIVATE fg_bench_table_logic fg_io fg_sim fg_test_support
                      Threads::Threads)
add_dependencies(fg-bench-table firegimbal)
# It inherits the test programs' compile options from fg_test_support (-O0 in the normal
# preset): only the harness's own code; what it measures (EncoderPool, the encoders, the
# daemon) is in the libraries and programs, built RelWithDebInfo.

# The smoke pass (label bench, FG_BENCH_SMOKE): the whole harness on tiny frames for a few
# seconds each, so it cannot rot; it asserts that the table is written, no timing.
add_test(NAME bench.smoke.fg-bench-table
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:fg-bench-table>
                 -DOUT=${PROJECT_BINARY_DIR}/bench-smoke
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/smoke_check.cmake)
set_tests_properties(bench.smoke.fg-bench-table PROPERTIES LABELS bench TIMEOUT 300 RUN_SERIAL TRUE
                     ENVIRONMENT FG_BENCH_SMOKE=1)
