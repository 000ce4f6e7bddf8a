#include "app/display.hpp"

#include <spdlog/spdlog.h>

#include <opencv2/core.hpp>
#include <opencv2/highgui.hpp>
#include <opencv2/imgproc.hpp>

#include "app/display_check.hpp"

namespace fg {

namespace {

using namespace std::chrono_literals;

constexpr int kColumns = 2;  // up to four cameras: a 2 x 2 grid

cv::Mat compose(const std::map<std::string, Thumbnail>& tiles, int cell_w, int cell_h) {
    const int n = static_cast<int>(tiles.size());
    const int cols = std::min(n, kColumns), rows = (n + kColumns - 1) / kColumns;
    cv::Mat canvas(rows * cell_h, cols * cell_w, CV_8UC3, cv::Scalar(40, 40, 40));
    int i = 0;
    for (const auto& [camera, t] : tiles) {
        const cv::Rect cell((i % kColumns) * cell_w, (i / kColumns) * cell_h,
                            static_cast<int>(t.width), static_cast<int>(t.height));
        const cv::Mat tile(static_cast<int>(t.height), static_cast<int>(t.width), CV_8UC3,
                           const_cast<std::uint8_t*>(t.bgr.data()));
        tile.copyTo(canvas(cell));
        cv::putText(canvas, camera, cell.tl() + cv::Point(8, 24), cv::FONT_HERSHEY_SIMPLEX, 0.7,
                    cv::Scalar(0, 255, 255), 2);
        ++i;
    }
    return canvas;
}

}  // namespace

FrameDisplay::FrameDisplay(DisplaySettings settings)
    : settings_(std::move(settings)), thread_([this](std::stop_token st) { run(st); }) {}

FrameDisplay::~FrameDisplay() {
    thread_.request_stop();
    thread_.join();
}

void FrameDisplay::offer(const Frame& frame) {
    if (failed_.load()) return;
    Thumbnail t = make_thumbnail(frame, settings_.tile_max);
    if (t.bgr.empty()) return;
    {
        std::lock_guard lock(mutex_);
        auto [it, inserted] = pending_.insert_or_assign(frame.camera, std::move(t));
        if (!inserted) ++dropped_;
    }
    wake_.notify_one();
}

// Display thread.
bool FrameDisplay::open_window() {
    if (const std::string why = check_x_display(); !why.empty()) {
        spdlog::error("display: {}; --display is off, capturing goes on", why);
        return false;
    }
    spdlog::info("display: X display {} open; the window '{}' appears with the first frame",
                 std::getenv("DISPLAY"), settings_.title);
    return true;
}

// Display thread: every tile it has seen stays, replaced by its camera's next frame.
void FrameDisplay::show(std::map<std::string, Thumbnail>& tiles) {
    int cell_w = 0, cell_h = 0;
    for (const auto& [camera, t] : tiles) {
        cell_w = std::max(cell_w, static_cast<int>(t.width));
        cell_h = std::max(cell_h, static_cast<int>(t.height));
    }
    const cv::Mat canvas = compose(tiles, cell_w, cell_h);
    if (canvas.cols != window_w_ || canvas.rows != window_h_) {  // new, or a camera joined
        if (window_w_ == 0) {
            cv::namedWindow(settings_.title, cv::WINDOW_AUTOSIZE | cv::WINDOW_GUI_NORMAL);
            spdlog::info("display: window '{}' open", settings_.title);
        }
        cv::resizeWindow(settings_.title, canvas.cols, canvas.rows);
        window_w_ = canvas.cols;
        window_h_ = canvas.rows;
    }
    cv::imshow(settings_.title, canvas);
}

void FrameDisplay::run(std::stop_token stop) {
    if (!open_window()) {
        failed_ = true;
        std::lock_guard lock(mutex_);
        pending_.clear();
        return;
    }
    std::map<std::string, Thumbnail> tiles;
    try {
        while (!stop.stop_requested()) {
            std::map<std::string, Thumbnail> fresh;
            {
                std::unique_lock lock(mutex_);
                wake_.wait_for(lock, stop, 100ms, [this] { return !pending_.empty(); });
                fresh.swap(pending_);
            }
            for (auto& [camera, t] : fresh)
                tiles.insert_or_assign(camera, std::move(t));
            if (!fresh.empty()) {
                show(tiles);
                shown_ += fresh.size();
            }
            if (window_w_ > 0) cv::waitKey(1);  // lets Qt paint and handle the window's events
        }
        if (window_w_ > 0) cv::destroyAllWindows();
    } catch (const cv::Exception& e) {
        failed_ = true;
        spdlog::error("display: window failed ({}); --display is off, capturing goes on", e.what());
    }
}

}  // namespace fg
