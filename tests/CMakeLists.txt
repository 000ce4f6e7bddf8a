# Three layers (DESIGN.md 3): unit (pure core, fake time), integration (real
# peers: pty simulator, mosquitto, djxl), e2e (the real binaries).
# One executable per test file, so a test file is one target to build and run.
include(GoogleTest)

file(GLOB FG_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(fg_test_support STATIC ${FG_SUPPORT_SOURCES})
target_include_directories(fg_test_support PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(fg_test_support PUBLIC fg_core Boost::headers PahoMqttCpp::paho-mqttpp3
                      GTest::gtest Threads::Threads)
# The sanitizer presets compile the test programs (not the code they test) without
# optimisation: most of a sanitizer build's compile time is optimising instrumented
# gtest bodies, which run once (docs/development.md, What each stage costs).
set(FG_TEST_COMPILE_OPTIONS "" CACHE STRING "Extra compile options of the test programs (the sanitizer presets: -O0)")
target_compile_options(fg_test_support PUBLIC ${FG_TEST_COMPILE_OPTIONS})
target_compile_definitions(fg_test_support PUBLIC
    FG_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    FG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The test programs whose tests run under ThreadSanitizer too (label `concurrency`, the
# `tsan` presets; docs/development.md): every test that has more than one thread of ours
# or a library's callback thread: the serial link and homing (io thread + simulator),
# the encoder pool, our threaded encoder and libjxl's, Paho's and Aravis's callbacks,
# the simulated cameras, and every e2e test (the daemon's loop, a real process).
set(FG_CONCURRENCY_TEST_PROGRAMS
    serial_link_test homing_test sim_controller_test sim_unplug_test sim_camera_test encoder_pool_test
    fast_lossless_test jxl_encoder_test mqtt_link_test encoder_pool_preview_test)
# Not under TSan: Aravis hands buffers to its stream and heartbeat threads through GLib's
# GMutex/GCond/GAsyncQueue, which GLib builds on raw futexes TSan cannot see, so every
# hand-off is a false race inside libaravis/libgio/libglib; ignoring those libraries'
# interceptors (called_from_lib) then breaks TSan's view of the mutexes GLib shares with
# them. A suppression broad enough would also hide a real race in our Aravis callbacks,
# so the tests that use an Aravis camera run under ASan+UBSan only (docs/development.md).
# display_test: the daemon's --display window is OpenCV highgui on Qt 5 (not built with
# TSan), whose own threads (QDBusConnection) race in Qt's allocations as TSan sees them,
# and the window misses the test's deadlines at TSan's speed.
# clock_e2e_test: it starts the daemon under libfaketime (LD_PRELOAD libfaketimeMT), whose
# pthread_cond_timedwait wrapper apparently hides the wait's unlock from TSan: Paho's waits
# are reported as a "double lock" inside libpaho-mqtt3as (docs/development.md).
# soak_*_e2e_test: fg-soak drives a whole tower for a short soak; like
# e2e.Soak.ATwentySecondSoak... (a plain CTest, no concurrency label) it is a driver of the
# daemon's e2e tests, which run under TSan themselves; soak_camera_killed_e2e_test also
# has an Aravis camera (above), as has soak_start_faults_e2e_test.
# image_rate_cap_e2e_test: a throughput measurement (a minute of chunks at a rate cap the
# cameras must outproduce); at TSan's speed they do not. The image lane's threads are
# the daemon's own, under TSan in image_delivery_e2e_test.
set(FG_TSAN_EXCLUDED_PROGRAMS aravis_camera_test aravis_e2e_test capture_hold_e2e_test
    camera_faults_e2e_test clock_e2e_test
    display_test soak_serial_removed_e2e_test soak_camera_killed_e2e_test
    soak_start_faults_e2e_test image_rate_cap_e2e_test)
# Not built in the ASan tree: image_rate_cap_e2e_test, the throughput measurement above
# (65 s, a minute's window). Its code paths (the lane, the pacer, the chunk reads) run
# under ASan in image_delivery_e2e_test and the BrokerSessionImages unit tests; the minute
# itself finds no memory error they do not, and CI has a 45-minute budget.
set(FG_ASAN_EXCLUDED_PROGRAMS image_rate_cap_e2e_test)
# Tests that measure wall-clock behaviour of several processes (frames on a display,
# a terminal session, a broker restart, four cameras): they run alone (RUN_SERIAL),
# after the parallel ones, so the load of a neighbour cannot make them miss a deadline.
# Each as `program:test`, so a renamed test is an error rather than a lost property.
set(FG_SERIAL_TESTS
    display_test:e2e.DisplayE2E.WindowShowsTheFramesOnXvfb
    console_e2e_test:e2e.ConsoleE2E.SessionOnATerminal
    delivery_e2e_test:e2e.Delivery.BrokerKilledAndRestartedLosesNoCamEvent
    aravis_e2e_test:e2e.AravisE2E.FourCamerasEveryKeptFrameSavedAndAnnouncedAndOneSurvivesAKill)
# Not here: the three short soaks (soak_*_e2e_test, 16 to 45 s each). Their recovery bounds are
# tens of seconds, so a neighbour's load does not threaten them, and run alone they would
# add about two minutes of wall time to CI (normal and ASan suites).

# In a sanitizer build every test is inside the fixture that clears the sanitizers' log
# files before and fails if any report was written (tests/sanitizers/sanitizer_logs.cmake).
set(FG_FIXTURE_PROPERTIES "")
if(FG_SANITIZE OR FG_TSAN)
    set(FG_FIXTURE_PROPERTIES FIXTURES_REQUIRED sanitizer_logs)
    foreach(mode clear check)
        add_test(NAME sanitizer.logs.${mode}
                 COMMAND ${CMAKE_COMMAND} -DMODE=${mode}
                         -P ${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/sanitizer_logs.cmake)
    endforeach()
    set_tests_properties(sanitizer.logs.clear PROPERTIES FIXTURES_SETUP sanitizer_logs)
    set_tests_properties(sanitizer.logs.check PROPERTIES FIXTURES_CLEANUP sanitizer_logs)
endif()

# What the generated test-properties script (below) does to each test program's tests.
set(FG_TEST_PROPERTIES_SCRIPT "")
add_custom_target(fg_concurrency_tests)

function(fg_add_tests layer libs)
    file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp)
    foreach(file ${files})
        get_filename_component(name ${file} NAME_WE)
        if(FG_SANITIZE AND name IN_LIST FG_ASAN_EXCLUDED_PROGRAMS)
            continue()
        endif()
        add_executable(${name} ${file})
        target_link_libraries(${name} PRIVATE ${libs} fg_test_support GTest::gtest_main GTest::gmock)
        # Integration and e2e tests start the real programs: build them first.
        if(NOT layer STREQUAL "unit")
            add_dependencies(${name} firegimbal firegimbal-sim firegimbalctl scene_dump fg-jxl-encode)
        endif()
        gtest_discover_tests(${name} TEST_PREFIX "${layer}." DISCOVERY_TIMEOUT 30
                             TEST_LIST ${name}_TESTS
                             PROPERTIES LABELS ${layer} ${FG_FIXTURE_PROPERTIES})
        if((layer STREQUAL "e2e" OR name IN_LIST FG_CONCURRENCY_TEST_PROGRAMS)
           AND NOT name IN_LIST FG_TSAN_EXCLUDED_PROGRAMS)
            add_dependencies(fg_concurrency_tests ${name})
            string(APPEND FG_TEST_PROPERTIES_SCRIPT "fg_label(${name} \"${layer};concurrency\")\n")
        endif()
    endforeach()
    set(FG_TEST_PROPERTIES_SCRIPT "${FG_TEST_PROPERTIES_SCRIPT}" PARENT_SCOPE)
endfunction()

# Unit tests of app classes (BrokerSession, CommandHandler, CaptureDriver) stand on
# fakes (support/fake_mqtt_link) and a manually run io_context: they link fg_app.
fg_add_tests(unit "fg_app")
fg_add_tests(integration "fg_app;fg_io;fg_sim")
fg_add_tests(e2e "fg_core")
# The panorama's tile is checked against its source frame shrunk the same way (OpenCV's
# INTER_AREA), and firegimbalctl's PNG read back (libpng, as ctl writes it).
find_package(PNG REQUIRED)
target_include_directories(panorama_e2e_test SYSTEM PRIVATE ${FG_OPENCV_INCLUDE_DIR})
target_link_libraries(panorama_e2e_test PRIVATE ${FG_OPENCV_imgproc} ${FG_OPENCV_core} PNG::PNG)

# fg-soak (tools/soak): its pure logic's unit tests, and a 20 s soak with three faults so the
# driver cannot rot (`make soak` runs the long one; docs/reliability.md, Soak).
add_subdirectory(${PROJECT_SOURCE_DIR}/tools/soak ${PROJECT_BINARY_DIR}/tools/soak)
target_link_libraries(soak_logic_test PRIVATE fg_soak_logic)
target_link_libraries(soak_fault_kinds_test PRIVATE fg_soak_logic)
target_link_libraries(soak_storage_test PRIVATE fg_soak_storage)
target_link_libraries(soak_serial_removed_test PRIVATE fg_soak_logic)
target_link_libraries(soak_camera_killed_test PRIVATE fg_soak_logic)
target_link_libraries(soak_start_faults_test PRIVATE fg_soak_logic)
add_dependencies(soak_camera_killed_e2e_test fg-soak)
add_dependencies(soak_serial_removed_e2e_test fg-soak)
add_dependencies(soak_start_faults_e2e_test fg-soak)
add_test(NAME e2e.Soak.ATwentySecondSoakWithThreeFaultsReconcilesEveryCamEvent
         COMMAND fg-soak --duration 20s --seed 11 --gap 3-4 --hold 1-2
                 --faults camera_off,daemon_kill,broker_kill --out ${PROJECT_BINARY_DIR}/soak-smoke)
set_tests_properties(e2e.Soak.ATwentySecondSoakWithThreeFaultsReconcilesEveryCamEvent PROPERTIES
                     LABELS e2e RUN_SERIAL TRUE TIMEOUT 300 ${FG_FIXTURE_PROPERTIES})

# fg-bench-table (tools/bench_table): `make bench`'s table; its smoke pass (label bench).
add_subdirectory(${PROJECT_SOURCE_DIR}/tools/bench_table ${PROJECT_BINARY_DIR}/tools/bench_table)
target_link_libraries(bench_figures_test PRIVATE fg_bench_table_logic)

# The install rules put the three programs and the demo image where GNUInstallDirs says.
add_test(NAME build.install
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DPREFIX=${PROJECT_BINARY_DIR}/install-check
                 -DBINDIR=${CMAKE_INSTALL_BINDIR} -DDATADIR=${CMAKE_INSTALL_DATADIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_check.cmake)
set_tests_properties(build.install PROPERTIES LABELS e2e ${FG_FIXTURE_PROPERTIES})

# The systemd unit: `systemd-analyze verify` without a warning and `security`
# at or below exposure 2.0 (the threshold is in tenths); docs/operations.md.
add_test(NAME service.unit
         COMMAND ${CMAKE_COMMAND} -DUNIT=${PROJECT_SOURCE_DIR}/systemd/firegimbal.service
                 -DPROGRAM=$<TARGET_FILE:firegimbal> -DWORK_DIR=${PROJECT_BINARY_DIR}/unit-check
                 -DTHRESHOLD=20 -P ${CMAKE_CURRENT_SOURCE_DIR}/systemd_unit_check.cmake)
set_tests_properties(service.unit PROPERTIES LABELS "service" SKIP_REGULAR_EXPRESSION "SKIP:"
                     ${FG_FIXTURE_PROPERTIES})

# `make package`: the .deb's files, conffile, scripts, dependencies, lintian
# (about a minute: `ctest -L package` runs it alone). Not in a sanitizer tree, which is
# never packaged (Makefile, package).
if(NOT FG_SANITIZE AND NOT FG_TSAN)
    add_test(NAME package.deb
             COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                     -DBUILD_DIR=${PROJECT_BINARY_DIR} -DFG_WERROR=${FG_WERROR}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/package_check.cmake)
    set_tests_properties(package.deb PROPERTIES LABELS "package" TIMEOUT 600)
endif()

# The man pages say what --help says (same options), for this version.
add_test(NAME man.pages
         COMMAND ${CMAKE_COMMAND} -DBIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                 -DMAN_DIR=${PROJECT_BINARY_DIR}/man -DVERSION=${PROJECT_VERSION}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/man_page_check.cmake)
set_tests_properties(man.pages PROPERTIES LABELS "package" ${FG_FIXTURE_PROPERTIES})

# A property for a few tests (or a second label) cannot go through gtest_discover_tests,
# whose PROPERTIES apply to a whole program and take one value each: this CTest script
# runs after the discovered tests are defined and sets them by name.
foreach(entry ${FG_SERIAL_TESTS})
    string(REPLACE ":" " " entry "${entry}")
    string(APPEND FG_TEST_PROPERTIES_SCRIPT "fg_run_serial(${entry})\n")
endforeach()
configure_file(test_properties.cmake.in test_properties.cmake @ONLY)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
             ${CMAKE_CURRENT_BINARY_DIR}/test_properties.cmake)

# firegimbal-ingest (tools/ingest, docs/ingest.md): its tests link the program's library
# (its pure logic and names on disk); the e2e tests also run the program.
foreach(t ingest_plan_test ingest_catch_up_test ingest_config_test ingest_staging_test)
    target_link_libraries(${t} PRIVATE fg_ingest)
endforeach()
foreach(t ingest_e2e_test ingest_fetch_e2e_test ingest_workers_e2e_test ingest_tower_e2e_test
        station_e2e_test)
    target_link_libraries(${t} PRIVATE fg_ingest)
    add_dependencies(${t} firegimbal-ingest)
endforeach()
# ingest_bench's smoke pass (8 small files through one and two workers), like bench/'s.
if(TARGET ingest_bench)
    add_test(NAME bench.smoke.ingest_bench COMMAND ingest_bench --benchmark_min_time=0.001)
    set_tests_properties(bench.smoke.ingest_bench PROPERTIES LABELS bench TIMEOUT 300
                         ENVIRONMENT FG_BENCH_SMOKE=1 ${FG_FIXTURE_PROPERTIES})
endif()
