#pragma once
// A camera behind five methods. Backends: sim (rendered scene), aravis (GenICam).
//
// Ownership: each Frame handed to on_frame is owned by the receiver (moved).
// Threads: on_frame and on_state run on a camera thread (never the control
// loop); the app posts them onto its loop. trigger() never blocks the caller.

#include <functional>
#include <string>

#include "core/frame.hpp"
#include "core/messages.hpp"

namespace fg {

class Camera {
  public:
    struct Handlers {
        std::function<void(Frame frame)> on_frame;
        /// online == false carries the reason; called on every change.
        std::function<void(bool online, const std::string& reason)> on_state;
        /// A kept trigger (tag.keep) whose frame will never come: every retry failed.
        /// The capture cycle waits for this or the frame before the gimbal moves on.
        /// May be empty.
        std::function<void(const TriggerTag& tag, const std::string& problem)> on_frame_failed;
        /// Called first on the camera's own thread (its scheduling: io/thread_priority).
        /// May be empty.
        std::function<void()> on_thread_start;
    };

    virtual ~Camera() = default;
    virtual const std::string& name() const = 0;
    /// Open the device (or keep retrying in the background) and start delivering frames.
    virtual void start(Handlers handlers) = 0;
    /// Ask for one frame, tagged so the app knows which trigger it answers. False when
    /// the trigger was refused (offline, queue full): no answer will come for it.
    virtual bool trigger(const TriggerTag& tag) = 0;
    virtual bool online() const = 0;
    /// Begin stopping without waiting, so several cameras stop in parallel; stop()
    /// then waits. Backends that stop at once need not override it.
    virtual void request_stop() {}
    /// Stop delivering; no handler runs after stop() returns.
    virtual void stop() = 0;
    /// Counters for Status (thread-safe; any thread). Backends without any report zeros.
    virtual CameraCounters counters() const { return {}; }
};

}  // namespace fg
