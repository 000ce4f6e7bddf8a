cmake_minimum_required(VERSION 3.25)
project(firegimbal VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(FG_WERROR "Treat warnings as errors (CI)" OFF)
option(FG_FUZZ_ONLY "Build only core and the libFuzzer targets (clang)" OFF)
option(FG_SANITIZE "Build with ASan and UBSan" OFF)
option(FG_TSAN "Build with ThreadSanitizer" OFF)
# The sanitizer presets turn this off to make their builds cheaper
# (docs/development.md, "What each stage costs").
option(FG_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" ON)
if(FG_SANITIZE AND FG_TSAN)
    message(FATAL_ERROR "FG_SANITIZE (ASan+UBSan) and FG_TSAN cannot be combined: "
                        "use one build folder for each (CMakePresets.json: asan, tsan)")
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(FG_WERROR)
    add_compile_options(-Werror)
endif()
if(FG_SANITIZE)
    # gcc 12 reports -Wmaybe-uninitialized false positives inside std::variant
    # once ASan instruments it; the plain -Werror build keeps that warning.
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                        -fno-omit-frame-pointer -Wno-maybe-uninitialized)
    add_link_options(-fsanitize=address,undefined)
endif()
if(FG_TSAN)
    # gcc 12 warns (-Wtsan) that TSan does not model std::atomic_thread_fence, which
    # Asio's headers use; the fences are Asio's, our code synchronises with mutexes
    # and atomics TSan does see.
    add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        add_compile_options(-Wno-tsan)
    endif()
    add_link_options(-fsanitize=thread)
endif()

include(GNUInstallDirs)

# The version every program prints and Status reports: a generated header
# (fg/version.hpp), so a version bump rebuilds only the files that include it.
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/generated/fg/version.hpp @ONLY)
# [clock] earliest defaults to the build date (string(TIMESTAMP) honours SOURCE_DATE_EPOCH).
string(TIMESTAMP FG_BUILD_DATE "%Y-%m-%d" UTC)
configure_file(cmake/build_date.hpp.in ${PROJECT_BINARY_DIR}/generated/fg/build_date.hpp @ONLY)
add_library(fg_version INTERFACE)
target_include_directories(fg_version INTERFACE ${PROJECT_BINARY_DIR}/generated)

include(cmake/Dependencies.cmake)

if(FG_FUZZ_ONLY)
    # Coverage instrumentation for core, so the fuzzers see inside the parsers.
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined)
endif()

add_subdirectory(src/core)
add_subdirectory(src/fastjxl)
if(FG_FUZZ_ONLY)
    enable_testing()
    add_subdirectory(fuzz)
    return()
endif()

add_subdirectory(src/io)
add_subdirectory(sim)
add_subdirectory(src/app)
add_subdirectory(tools)

enable_testing()
add_subdirectory(tests)
if(FG_BUILD_BENCHMARKS)
    add_subdirectory(bench)
endif()

# The Debian package, man pages and docs (make package).
include(cmake/Packaging.cmake)
