# sim: the simulated tower (motor controller over a pty, rendered scene).
file(GLOB FG_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER FG_SIM_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(fg_sim STATIC ${FG_SIM_SOURCES})
target_include_directories(fg_sim PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(fg_sim PUBLIC fg_core Boost::headers Threads::Threads PRIVATE spdlog::spdlog)

add_executable(firegimbal-sim main.cpp)
target_link_libraries(firegimbal-sim PRIVATE fg_sim Boost::program_options spdlog::spdlog fg_version)
install(TARGETS firegimbal-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
