# core: pure logic (no clock, socket or file), linked by the programs and every test.
# Sources are globbed so each new codec or state machine is one .hpp/.cpp pair.
file(GLOB FG_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fg_core STATIC ${FG_CORE_SOURCES})
target_include_directories(fg_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
# No logger in core (it is pure); inih is an implementation detail of config_parser.cpp.
target_link_libraries(fg_core PUBLIC nlohmann_json::nlohmann_json PRIVATE PkgConfig::INIH)
# boost/crc.hpp (core/outbox_journal_codec.cpp): header-only.
target_link_libraries(fg_core PRIVATE Boost::headers)
# fg/build_date.hpp: the default of [clock] earliest (core/config_keys_live.cpp).
target_link_libraries(fg_core PRIVATE fg_version)
# core/sha256.cpp: OpenSSL's EVP digest (the whole-file hash of image delivery).
target_link_libraries(fg_core PRIVATE OpenSSL::Crypto)
