# io: one adapter per outside thing (serial, MQTT, cameras, encoder, disk).
file(GLOB_RECURSE FG_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fg_io STATIC ${FG_IO_SOURCES})
target_include_directories(fg_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
# No fg_sim: the simulated camera draws through the SimScene interface, and the
# app wires the sim library's renderer into it (app/rendered_scene.*).
target_link_libraries(fg_io PUBLIC fg_core fg_fastjxl Boost::headers PahoMqttCpp::paho-mqttpp3
                      PkgConfig::JXL PkgConfig::ARAVIS Threads::Threads PRIVATE spdlog::spdlog PkgConfig::SYSTEMD)
# The preview's downscale (io/preview_encoder.cpp, [delivery] mode = preview): OpenCV's
# core and imgproc only, not highgui (that is the app's --display window).
target_include_directories(fg_io SYSTEM PRIVATE ${FG_OPENCV_INCLUDE_DIR})
target_link_libraries(fg_io PRIVATE ${FG_OPENCV_imgproc} ${FG_OPENCV_core})
