# fg-soak: the accelerated soak (docs/reliability.md, "Soak"; `make soak`). Included from
# tests/CMakeLists.txt because it runs the daemon with the test support code (mosquitto,
# tmpfs, processes); not installed, so never in the package.
# fg_soak_logic: the pure parts (schedule, reconciliation, fit, recovery, report, options,
# descriptor census), which tests/unit/soak_logic_test.cpp links.
add_library(fg_soak_logic STATIC fault_schedule.cpp reconcile.cpp flat_fit.cpp recovery.cpp
            fault_evidence.cpp status_fields.cpp serial_evidence.cpp camera_evidence.cpp
            restart_evidence.cpp soak_report.cpp soak_options.cpp descriptor_census.cpp)
target_include_directories(fg_soak_logic PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fg_soak_logic PUBLIC fg_core nlohmann_json::nlohmann_json)

# fg_soak_storage: the soak's own disk faults (the image ledger and its deleted root, the
# read-only view), which tests/integration/soak_storage_test.cpp runs on a real tmpfs.
add_library(fg_soak_storage STATIC image_ledger.cpp read_only_view.cpp)
target_include_directories(fg_soak_storage PUBLIC ${PROJECT_SOURCE_DIR})

add_executable(fg-soak main.cpp soak_run.cpp soak_faults.cpp soak_faults_camera.cpp
               soak_faults_restart.cpp soak_tower.cpp soak_subscriber.cpp broker_gate.cpp)
target_link_libraries(fg-soak PRIVATE fg_soak_logic fg_soak_storage fg_test_support
                      PahoMqttCpp::paho-mqttpp3 Threads::Threads)
add_dependencies(fg-soak firegimbal)
