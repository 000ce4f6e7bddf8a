# Every dependency comes from Debian 12 (scripts/install-deps.sh installs them).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(spdlog REQUIRED)
pkg_check_modules(INIH REQUIRED IMPORTED_TARGET inih)
# libjxl: the encoder (io) and, in the fuzz build, the decoder fast_lossless_fuzz checks against.
pkg_check_modules(JXL REQUIRED IMPORTED_TARGET libjxl libjxl_threads)
# Header-only Boost for core (boost/crc.hpp in the outbox journal codec), fuzz build too.
find_package(Boost 1.74 REQUIRED)
# SHA-256 of delivered images (core/sha256): OpenSSL's libcrypto, fuzz build too.
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)

if(NOT FG_FUZZ_ONLY)
    find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
    find_package(PahoMqttCpp REQUIRED)
    # Aravis 0.8 (GenICam cameras); its .pc also needs libusb-1.0-0-dev.
    pkg_check_modules(ARAVIS REQUIRED IMPORTED_TARGET aravis-0.8)
    # sd_notify (io/systemd_notifier): READY, STATUS, the watchdog under systemd.
    pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
    # --display: OpenCV highgui (Qt backend on Debian 12) for the window, X11 to check that
    # a display can be opened before Qt would abort the process.
    # The split libopencv-*-dev packages ship no CMake config or .pc file: find them by hand.
    find_path(FG_OPENCV_INCLUDE_DIR opencv2/highgui.hpp PATH_SUFFIXES opencv4 REQUIRED)
    add_library(fg_opencv INTERFACE)
    target_include_directories(fg_opencv SYSTEM INTERFACE ${FG_OPENCV_INCLUDE_DIR})
    foreach(module core imgproc highgui)
        find_library(FG_OPENCV_${module} opencv_${module} REQUIRED)
        target_link_libraries(fg_opencv INTERFACE ${FG_OPENCV_${module}})
    endforeach()
    pkg_check_modules(X11 REQUIRED IMPORTED_TARGET x11)
    find_package(GTest REQUIRED)
    find_package(benchmark REQUIRED)
endif()
