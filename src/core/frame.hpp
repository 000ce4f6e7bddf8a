#pragma once
// A captured image on its way from a camera to disk.

#include <cstdint>
#include <string>
#include <vector>

#include "core/pixel_buffer.hpp"
#include "core/time.hpp"

namespace fg {

enum class PixelFormat { Mono8, RGB8 };

/// How the stored image is oriented relative to the sensor.
enum class Rotation { Ccw90, None };

inline int channels(PixelFormat f) {
    return f == PixelFormat::Mono8 ? 1 : 3;
}

/// Why a camera was asked for a frame. Settle frames (keep == false) are dropped.
struct TriggerTag {
    std::uint64_t cycle = 0;
    int index = 0;              ///< 0-based position in the cycle's trigger sequence
    bool keep = false;          ///< the last trigger of the cycle: the frame that is saved
    double heading_deg = 0.0;   ///< gimbal heading at trigger time
    UnixMs unix_ms = 0;         ///< wall clock at trigger time: the file's name
    bool clock_trusted = true;  ///< false: the wall clock was not trusted (core/clock_trust)
};

/// An owned image: the encoder queue holds these. Move-only (PixelBuffer): a frame's
/// pixels travel from the camera to the encoder without a copy, and go back to their
/// camera's PixelPool when the frame is destroyed.
struct Frame {
    std::string camera;  ///< name in paths and CamEvents (RGB, ACR, NIR, ...)
    PixelFormat format = PixelFormat::Mono8;
    std::uint32_t width = 0;   ///< sensor columns
    std::uint32_t height = 0;  ///< sensor rows
    PixelBuffer pixels;        ///< rows top to bottom, tightly packed
    Rotation rotate = Rotation::Ccw90;
    TriggerTag tag;
};

/// Heading as CamEvents carry it: degrees x 10, rounded, in [0, 3600).
int heading_decidegrees(double heading_deg);

}  // namespace fg
