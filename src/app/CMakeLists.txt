# app: wiring. fg_app holds everything but main() so black-box tests can link it.
file(GLOB FG_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER FG_APP_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(fg_app STATIC ${FG_APP_SOURCES})
target_include_directories(fg_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fg_app PUBLIC fg_io fg_sim spdlog::spdlog Boost::program_options fg_version)
# --display (app/display.*) and --demo's asset search (app/demo_asset.*).
target_link_libraries(fg_app PRIVATE fg_opencv PkgConfig::X11)
target_compile_definitions(fg_app PRIVATE FG_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
# Xlib.h defines None, Status, Bool... as macros: in the sanitizer presets' unity build they
# would leak into the files batched after display_check.cpp (CommandArg::None broke).
set_source_files_properties(display_check.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
install(FILES ${PROJECT_SOURCE_DIR}/assets/test_smoke.jxl
        DESTINATION ${CMAKE_INSTALL_DATADIR}/firegimbal)

add_executable(firegimbal main.cpp)
target_link_libraries(firegimbal PRIVATE fg_app)
install(TARGETS firegimbal RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
