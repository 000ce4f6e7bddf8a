add_executable(firegimbalctl firegimbalctl.cpp)
target_link_libraries(firegimbalctl PRIVATE fg_core PahoMqttCpp::paho-mqttpp3 Boost::program_options)
