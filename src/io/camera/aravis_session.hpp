#pragma once
// One open connection to a GenICam camera through Aravis: device, camera
// configuration and a started stream with its buffers. Created, used and
// destroyed on the owning AravisCamera's thread only; it blocks (control
// calls take up to ~2.5 s on a camera that stopped answering).
//
// Buffers: each ArvBuffer wraps a std::vector the session owns, taken from the
// camera's PixelPool. A kept frame takes that vector (no copy) and another buffer
// from the pool replaces it on the stream at once, so the stream never runs short
// however many frames wait for the encoder; the frame's vector returns to the pool
// when the encoder is done with it. Settle frames and bad frames go straight back
// to the stream. A Bayer frame is debayered into a pool buffer and its mosaic
// buffer goes back to the stream.
//
// Threads: Aravis's stream thread fills buffers and queues them (the only
// hand-over), then emits `new-buffer`, which only wakes the waiting grab(); its
// heartbeat thread emits `control-lost`, which only calls `on_lost` (it must be
// thread-safe and must not block).
//
// Stopping: every wait for a frame (the warm-up one included) ends as soon as the
// stop token is set, and the constructor checks it between its control calls, so a
// stop waits for at most one control call in progress (~2.5 s on a dead camera).
//
// The image part of a buffer is used, not the whole payload: a camera may round
// PayloadSize up, add chunk data, or pad each row (core/image_rows.hpp).

#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <stop_token>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/frame.hpp"
#include "core/image_rows.hpp"
#include "core/pixel_pool.hpp"
#include "io/camera/aravis_handles.hpp"

namespace fg {

class AravisSession {
  public:
    enum class Outcome { Ok, Timeout, Incomplete, ControlError };
    struct Grab {
        Outcome outcome = Outcome::Timeout;
        std::string problem;      ///< what was wrong, for the log and Status
        std::uint64_t stale = 0;  ///< late frames of earlier triggers drained first
        PixelBuffer pixels;       ///< keep == true and Ok: Mono8 or RGB8 pixels
    };

    /// Opens `camera.device_id` (an IPv4 address directly, anything else through
    /// Aravis's device lookup, which may run discovery) and configures it.
    /// Throws AravisError naming the camera and what failed.
    /// Throws AravisError("... stopped") when `stop` is set while it configures.
    /// `pool` supplies the stream's buffers and takes the kept frames' back.
    AravisSession(const CameraConfig& camera, std::function<void()> on_lost,
                  std::shared_ptr<PixelPool> pool, std::stop_token stop = {});
    ~AravisSession();
    AravisSession(const AravisSession&) = delete;
    AravisSession& operator=(const AravisSession&) = delete;

    /// Software-triggers one frame and waits up to `timeout` for it (less when the
    /// stop token is set: Timeout, "stopped"); checks status, size and format. `keep`
    /// moves the packed pixels out (converted to RGB8 for Bayer), otherwise the
    /// buffer is reused at once.
    Grab grab(bool keep, std::chrono::milliseconds timeout);
    /// "model serial (address)" as the camera reports it.
    const std::string& description() const { return description_; }
    /// Marks the camera as gone, so destruction skips the control calls that would block.
    void mark_lost() { lost_ = true; }
    /// Aravis's stream thread: a buffer was queued (wakes grab()). Thread-safe.
    void notify_buffer();

  private:
    void open_device();
    void configure_format();
    void configure_region();
    void configure_exposure_gain();
    void configure_transport();
    void start_stream();
    void push_new_buffer();
    ArvBuffer* wait_for_buffer(std::chrono::milliseconds timeout);
    void check_stop() const;
    bool check_buffer(ArvBuffer* buffer, std::string& problem) const;
    ImageRows image_rows(ArvBuffer* buffer) const;
    void take_pixels(ArvBuffer* buffer, Grab& grab);
    [[noreturn]] void fail(const std::string& what, bool config_fault = false) const;

    const CameraConfig config_;
    const std::string format_;  // the GenICam PixelFormat written to the camera
    const std::function<void()> on_lost_;
    const std::shared_ptr<PixelPool> pool_;
    std::string description_;
    std::size_t payload_ = 0;
    ArvPixelFormat pixel_format_ = 0;  // as the camera reports it after configure_format()
    bool lost_ = false;
    gulong lost_handler_ = 0;
    gulong new_buffer_handler_ = 0;
    const std::stop_token stop_;
    std::mutex ready_mutex_;  // with ready_: the stream thread's new-buffer wake-up
    std::condition_variable_any ready_;

    // Declaration order = reverse destruction order: the stream (and the
    // buffers it still holds) goes before the camera, the vectors last.
    std::map<ArvBuffer*, std::vector<std::uint8_t>> storage_;
    GObjectPtr<ArvDevice> device_;
    GObjectPtr<ArvCamera> camera_;
    GObjectPtr<ArvStream> stream_;
};

}  // namespace fg
