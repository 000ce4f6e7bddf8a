# Three layers (DESIGN.md 3): unit (pure core, fake time), integration (real
# peers: pty simulator, mosquitto, djxl), e2e (the real binaries).
# One executable per test file, so a test file is one target to build and run.
include(GoogleTest)

file(GLOB FG_SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(fg_test_support STATIC ${FG_SUPPORT_SOURCES})
target_include_directories(fg_test_support PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(fg_test_support PUBLIC fg_core Boost::headers PahoMqttCpp::paho-mqttpp3
                      GTest::gtest Threads::Threads)
target_compile_definitions(fg_test_support PUBLIC
    FG_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    FG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

function(fg_add_tests layer libs)
    file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp)
    foreach(file ${files})
        get_filename_component(name ${file} NAME_WE)
        add_executable(${name} ${file})
        target_link_libraries(${name} PRIVATE ${libs} fg_test_support GTest::gtest_main GTest::gmock)
        # Integration and e2e tests start the real programs: build them first.
        if(NOT layer STREQUAL "unit")
            add_dependencies(${name} firegimbal firegimbal-sim firegimbalctl scene_dump fg-jxl-encode)
        endif()
        gtest_discover_tests(${name} TEST_PREFIX "${layer}." DISCOVERY_TIMEOUT 30
                             PROPERTIES LABELS ${layer})
    endforeach()
endfunction()

# Unit tests of app classes (BrokerSession, CommandHandler, CaptureDriver) stand on
# fakes (support/fake_mqtt_link) and a manually run io_context: they link fg_app.
fg_add_tests(unit "fg_app")
fg_add_tests(integration "fg_app;fg_io;fg_sim")
fg_add_tests(e2e "fg_core")

# The install rules put the three programs and the demo image where GNUInstallDirs says.
add_test(NAME build.install
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DPREFIX=${PROJECT_BINARY_DIR}/install-check
                 -DBINDIR=${CMAKE_INSTALL_BINDIR} -DDATADIR=${CMAKE_INSTALL_DATADIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_check.cmake)
set_tests_properties(build.install PROPERTIES LABELS e2e)

# The systemd unit: `systemd-analyze verify` without a warning and `security`
# at or below exposure 2.0 (the threshold is in tenths); docs/operations.md.
add_test(NAME service.unit
         COMMAND ${CMAKE_COMMAND} -DUNIT=${PROJECT_SOURCE_DIR}/systemd/firegimbal.service
                 -DPROGRAM=$<TARGET_FILE:firegimbal> -DWORK_DIR=${PROJECT_BINARY_DIR}/unit-check
                 -DTHRESHOLD=20 -P ${CMAKE_CURRENT_SOURCE_DIR}/systemd_unit_check.cmake)
set_tests_properties(service.unit PROPERTIES LABELS "service" SKIP_REGULAR_EXPRESSION "SKIP:")

# `make package`: the .deb's files, conffile, scripts, dependencies, lintian
# (about a minute: `ctest -L package` runs it alone).
add_test(NAME package.deb
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package_check.cmake)
set_tests_properties(package.deb PROPERTIES LABELS "package" TIMEOUT 600)

# The man pages say what --help says (same options), for this version.
add_test(NAME man.pages
         COMMAND ${CMAKE_COMMAND} -DBIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
                 -DMAN_DIR=${PROJECT_BINARY_DIR}/man -DVERSION=${PROJECT_VERSION}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/man_page_check.cmake)
set_tests_properties(man.pages PROPERTIES LABELS "package")
