# libFuzzer targets, one per parser of outside input; built only with clang.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "fuzz targets need clang (make fuzz sets it)")
endif()
file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(file ${files})
    get_filename_component(name ${file} NAME_WE)
    add_executable(${name} ${file})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${name} PRIVATE fg_core)
endforeach()
# The fast encoder's target also needs the encoder and libjxl's decoder as the oracle.
target_link_libraries(fast_lossless_fuzz PRIVATE fg_fastjxl PkgConfig::JXL)

# `ctest --preset fuzz` (make fuzz): each fuzzer for FG_FUZZ_SECONDS on a copy of its seed
# corpus, one test each so two run at once on two cores (scripts/run-fuzzers.sh).
set(FG_FUZZ_SECONDS 15 CACHE STRING "Seconds each fuzzer runs under ctest (make fuzz FUZZ_SECONDS=N)")
foreach(file ${files})
    get_filename_component(name ${file} NAME_WE)
    add_test(NAME fuzz.${name}
             COMMAND sh ${PROJECT_SOURCE_DIR}/scripts/run-fuzzers.sh ${PROJECT_BINARY_DIR}
                     ${FG_FUZZ_SECONDS} ${name})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz)
endforeach()
