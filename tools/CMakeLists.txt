# firegimbalctl: the operator CLI (docs/firegimbalctl.md), one file per subcommand group.
file(GLOB FG_CTL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ctl_*.cpp)
add_executable(firegimbalctl ${FG_CTL_SOURCES})
target_link_libraries(firegimbalctl PRIVATE fg_core PahoMqttCpp::paho-mqttpp3 Boost::program_options)
# `panorama` (ctl_panorama.cpp): libjxl's decoder, and libpng to write the PNG. Not OpenCV's
# imgcodecs: it loads GDAL (13 -> 148 shared libraries, 12 -> 235 ms for every command).
find_package(PNG REQUIRED)
target_link_libraries(firegimbalctl PRIVATE PkgConfig::JXL PNG::PNG)
install(TARGETS firegimbalctl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Regenerates assets/test_smoke.jxl (scripts/make-test-smoke.sh, docs/demo-and-display.md).
add_executable(make_test_smoke make_test_smoke.cpp)
target_link_libraries(make_test_smoke PRIVATE fg_io fg_sim)
# Writes one frame of the simulated scene as PPM to look at (docs/simulator-scene.md).
add_executable(scene_dump scene_dump.cpp)
target_link_libraries(scene_dump PRIVATE fg_sim)
# fg-jxl-encode: one PNM file -> one .jxl with the daemon's encoder code (docs/fast-lossless.md).
add_executable(fg-jxl-encode fg_jxl_encode.cpp pnm_file.cpp)
target_link_libraries(fg-jxl-encode PRIVATE fg_io)
# firegimbal-ingest: the station's archiver of chunked images (docs/ingest.md).
add_subdirectory(ingest)
