# Every dependency comes from Debian 12 (scripts/install-deps.sh installs them).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(spdlog REQUIRED)
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)

if(NOT FG_FUZZ_ONLY)
    find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
    find_package(PahoMqttCpp REQUIRED)
    pkg_check_modules(JXL REQUIRED IMPORTED_TARGET libjxl libjxl_threads)
    find_package(GTest REQUIRED)
    find_package(benchmark REQUIRED)
endif()
