#pragma once
// --display: a window (OpenCV highgui) showing the latest frame of every camera,
// one tile each, as the saved file shows it (rotation applied), shrunk.
//
// Off the capture path by construction: offer() only shrinks the frame
// (display_thumbnail.hpp, well under a millisecond) and swaps it into a
// one-slot-per-camera mailbox; all window work runs on the display's own
// thread. A frame not yet shown when the next one of its camera arrives is
// replaced (counted in dropped()): the window falls behind, never the capture.
//
// Failure: if no X display can be opened (DISPLAY unset or unreachable), or
// highgui throws, the display thread logs one clear error and ends; offer()
// then returns at once and the daemon keeps capturing.
//
// Threads: offer() and the counters are safe from any thread (the daemon calls
// offer() from encoder workers). The constructor starts the display thread, the
// only one that touches highgui (Qt's QApplication lives there); the destructor
// stops and joins it. highgui has no file descriptor to wait on, so while the
// window is open the thread wakes every 100 ms to let Qt redraw (cv::waitKey).

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <thread>

#include "app/display_thumbnail.hpp"

namespace fg {

struct DisplaySettings {
    std::string title = "firegimbal";  ///< window title
    std::uint32_t tile_max = 480;      ///< longest side of one camera's tile, px
};

class FrameDisplay {
  public:
    explicit FrameDisplay(DisplaySettings settings = {});
    ~FrameDisplay();
    FrameDisplay(const FrameDisplay&) = delete;
    FrameDisplay& operator=(const FrameDisplay&) = delete;

    /// Any thread: hands over a shrunk copy of `frame`; never blocks on the window.
    void offer(const Frame& frame);

    std::uint64_t shown() const { return shown_.load(); }      ///< thumbnails put on screen
    std::uint64_t dropped() const { return dropped_.load(); }  ///< replaced before shown
    bool failed() const { return failed_.load(); }             ///< the window could not be opened

  private:
    void run(std::stop_token stop);
    bool open_window();
    void show(std::map<std::string, Thumbnail>& tiles);

    const DisplaySettings settings_;
    std::mutex mutex_;
    std::condition_variable_any wake_;
    int window_w_ = 0, window_h_ = 0;           // display thread only; 0 until the window exists
    std::map<std::string, Thumbnail> pending_;  // guarded by mutex_; latest per camera
    std::atomic<bool> failed_{false};
    std::atomic<std::uint64_t> shown_{0}, dropped_{0};
    std::jthread thread_;  // last: joined before the members it uses go
};

}  // namespace fg
