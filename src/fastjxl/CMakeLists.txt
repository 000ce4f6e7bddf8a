# fastjxl: our own lossless JPEG XL encoder for 8-bit Mono8/RGB8 frames (docs/fast-lossless.md).
# Pure: bytes in, bytes out; no I/O, no logging, no dependency on the rest of firegimbal.
file(GLOB FG_FASTJXL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(fg_fastjxl STATIC ${FG_FASTJXL_SOURCES})
target_include_directories(fg_fastjxl PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fg_fastjxl PUBLIC Threads::Threads)
# The per-pixel loops are the whole cost of an encode: -O3 lets gcc vectorise the predictor rows.
target_compile_options(fg_fastjxl PRIVATE -O3)
