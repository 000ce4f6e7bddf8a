# firegimbal-ingest: the station's side of full delivery (docs/ingest.md). fg_ingest is
# everything but main(), so the unit tests link what the program runs.
# The pure parts (ingest_layout, ingest_plan, catch_up, ingest_metrics: no I/O, time
# passed in) are here rather than in src/core, which holds the tower's logic.
add_library(fg_ingest STATIC ingest_layout.cpp ingest_plan.cpp catch_up.cpp ingest_metrics.cpp
            ingest_config.cpp staging_area.cpp assembler.cpp ingest_worker.cpp ingest_client.cpp)
target_include_directories(fg_ingest PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fg_ingest PUBLIC fg_io fg_core PahoMqttCpp::paho-mqttpp3 spdlog::spdlog
                      Boost::program_options PRIVATE PkgConfig::INIH)
add_executable(firegimbal-ingest main.cpp)
target_link_libraries(firegimbal-ingest PRIVATE fg_ingest)
# Not installed yet: the .deb (tests/package_check.cmake) and man pages list three programs.

# ingest_bench: images/s and MB/s through one and two real workers and a local mosquitto
# (docs/ingest.md "Throughput"); `make bench` runs it like every bin/*_bench program.
if(FG_BUILD_BENCHMARKS)
    add_executable(ingest_bench ingest_bench.cpp)
    target_link_libraries(ingest_bench PRIVATE fg_ingest fg_test_support benchmark::benchmark)
    add_dependencies(ingest_bench firegimbal-ingest)
    # Its smoke pass is in tests/CMakeLists.txt (this folder comes before enable_testing).
endif()
