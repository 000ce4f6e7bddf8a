# fg-soak: the accelerated soak (docs/reliability.md, "Soak"; `make soak`). Included from
# tests/CMakeLists.txt because it runs the daemon with the test support code (mosquitto,
# tmpfs, processes); not installed, so never in the package.
# fg_soak_logic: the pure parts (schedule, reconciliation, fit, recovery, report, options),
# which tests/unit/soak_logic_test.cpp links.
add_library(fg_soak_logic STATIC fault_schedule.cpp reconcile.cpp flat_fit.cpp recovery.cpp
            soak_report.cpp soak_options.cpp)
target_include_directories(fg_soak_logic PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fg_soak_logic PUBLIC fg_core nlohmann_json::nlohmann_json)

add_executable(fg-soak main.cpp soak_run.cpp soak_tower.cpp soak_subscriber.cpp broker_gate.cpp
               image_ledger.cpp)
target_link_libraries(fg-soak PRIVATE fg_soak_logic fg_test_support PahoMqttCpp::paho-mqttpp3
                      Threads::Threads)
add_dependencies(fg-soak firegimbal)
