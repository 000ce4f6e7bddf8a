#pragma once
// One open connection to a GenICam camera through Aravis: device, camera
// configuration and a started stream with its buffers. Created, used and
// destroyed on the owning AravisCamera's thread only; it blocks (control
// calls take up to ~2.5 s on a camera that stopped answering).
//
// Buffers: each ArvBuffer wraps a std::vector the session owns. A kept frame
// takes that vector (no copy) and a fresh buffer replaces it on the stream;
// settle frames and bad frames go straight back to the stream.
//
// Threads: Aravis's stream thread fills buffers and queues them (the only
// hand-over); its heartbeat thread emits `control-lost`, which only calls
// `on_lost` (it must be thread-safe and must not block).

#include <chrono>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/frame.hpp"
#include "io/camera/aravis_handles.hpp"

namespace fg {

class AravisSession {
  public:
    enum class Outcome { Ok, Timeout, Incomplete, ControlError };
    struct Grab {
        Outcome outcome = Outcome::Timeout;
        std::string problem;               ///< what was wrong, for the log and Status
        std::uint64_t stale = 0;           ///< late frames of earlier triggers drained first
        std::vector<std::uint8_t> pixels;  ///< keep == true and Ok: Mono8 or RGB8 pixels
    };

    /// Opens `camera.device_id` (an IPv4 address directly, anything else through
    /// Aravis's device lookup, which may run discovery) and configures it.
    /// Throws AravisError naming the camera and what failed.
    AravisSession(const CameraConfig& camera, std::function<void()> on_lost);
    ~AravisSession();
    AravisSession(const AravisSession&) = delete;
    AravisSession& operator=(const AravisSession&) = delete;

    /// Software-triggers one frame and waits up to `timeout` for it; checks
    /// status, size and format. `keep` moves the pixels out (converted to RGB8
    /// for Bayer), otherwise the buffer is reused at once.
    Grab grab(bool keep, std::chrono::milliseconds timeout);
    /// "model serial (address)" as the camera reports it.
    const std::string& description() const { return description_; }
    /// Marks the camera as gone, so destruction skips the control calls that would block.
    void mark_lost() { lost_ = true; }

  private:
    void open_device();
    void configure_format();
    void configure_region();
    void configure_exposure_gain();
    void configure_transport();
    void start_stream();
    void push_new_buffer();
    bool check_buffer(ArvBuffer* buffer, std::string& problem) const;
    void take_pixels(ArvBuffer* buffer, Grab& grab);
    [[noreturn]] void fail(const std::string& what, bool config_fault = false) const;

    const CameraConfig config_;
    const std::string format_;  // the GenICam PixelFormat written to the camera
    const std::function<void()> on_lost_;
    std::string description_;
    std::size_t payload_ = 0;
    ArvPixelFormat pixel_format_ = 0;  // as the camera reports it after configure_format()
    bool lost_ = false;
    gulong lost_handler_ = 0;

    // Declaration order = reverse destruction order: the stream (and the
    // buffers it still holds) goes before the camera, the vectors last.
    std::map<ArvBuffer*, std::vector<std::uint8_t>> storage_;
    GObjectPtr<ArvDevice> device_;
    GObjectPtr<ArvCamera> camera_;
    GObjectPtr<ArvStream> stream_;
};

}  // namespace fg
