file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(file ${files})
    get_filename_component(name ${file} NAME_WE)
    add_executable(${name} ${file})
    target_link_libraries(${name} PRIVATE fg_io fg_sim benchmark::benchmark)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
    # A smoke pass in `make test` (one short run of every benchmark), so a benchmark that
    # no longer runs is a failing test rather than a surprise at the next `make bench`.
    # It measures nothing: the figures come from `make bench` on a quiet machine.
    add_test(NAME bench.smoke.${name} COMMAND ${name} --benchmark_min_time=0.001)
    set_tests_properties(bench.smoke.${name} PROPERTIES LABELS bench TIMEOUT 300
                         ENVIRONMENT FG_BENCH_SMOKE=1)
endforeach()

# jxl_settings_bench compares JPEG XL with baseline JPEG: libjpeg-turbo (libjpeg62-turbo-dev).
find_package(JPEG REQUIRED)
target_link_libraries(jxl_settings_bench PRIVATE JPEG::JPEG)
