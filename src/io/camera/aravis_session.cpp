#include "io/camera/aravis_session.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <algorithm>
#include <mutex>
#include <utility>

#include "io/camera/aravis_debayer.hpp"
#include "io/unique_fd.hpp"

namespace fg {

namespace {

constexpr int kGvcpPort = 3956;

bool is_ipv4(const std::string& s) {
    in_addr a{};
    return inet_pton(AF_INET, s.c_str(), &a) == 1;
}

// The local address the kernel routes to `device` through: the interface
// Aravis binds its control and stream sockets to. No packet is sent.
std::string local_address_for(const std::string& device) {
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(kGvcpPort);
    inet_pton(AF_INET, device.c_str(), &to.sin_addr);
    const UniqueFd fd(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0));
    if (!fd.valid()) return "0.0.0.0";
    sockaddr_in local{};
    socklen_t len = sizeof local;
    std::string result = "0.0.0.0";
    if (::connect(fd.get(), reinterpret_cast<sockaddr*>(&to), sizeof to) == 0 &&
        ::getsockname(fd.get(), reinterpret_cast<sockaddr*>(&local), &len) == 0) {
        char text[INET_ADDRSTRLEN] = {};
        if (inet_ntop(AF_INET, &local.sin_addr, text, sizeof text) != nullptr) result = text;
    }
    return result;
}

ArvAuto arv_auto(CameraAuto a) {
    switch (a) {
        case CameraAuto::Off:
            return ARV_AUTO_OFF;
        case CameraAuto::Once:
            return ARV_AUTO_ONCE;
        case CameraAuto::Continuous:
            return ARV_AUTO_CONTINUOUS;
    }
    return ARV_AUTO_OFF;
}

std::string sensor_format_of(const CameraConfig& c) {
    if (!c.sensor_format.empty()) return c.sensor_format;
    return c.pixel_format == PixelFormat::Mono8 ? "Mono8" : "RGB8";
}

// Control-lost arrives on Aravis's heartbeat thread: flag it, nothing more.
void on_control_lost(ArvGvDevice*, gpointer user_data) {
    (*static_cast<std::function<void()>*>(user_data))();
}

// Aravis's stream thread, after queueing a buffer: wake the camera thread's grab().
void on_new_buffer(ArvStream*, gpointer user_data) {
    static_cast<AravisSession*>(user_data)->notify_buffer();
}

}  // namespace

AravisSession::AravisSession(const CameraConfig& camera, std::function<void()> on_lost,
                             std::shared_ptr<PixelPool> pool, std::stop_token stop)
    : config_(camera),
      format_(sensor_format_of(camera)),
      on_lost_(std::move(on_lost)),
      pool_(std::move(pool)),
      stop_(std::move(stop)) {
    check_stop();
    open_device();
    GErrorSlot err;
    arv_camera_stop_acquisition(camera_.get(),
                                err.out());  // a previous session may have left it on
    for (void (AravisSession::*step)() :
         {&AravisSession::configure_format, &AravisSession::configure_region,
          &AravisSession::configure_exposure_gain, &AravisSession::configure_transport,
          &AravisSession::start_stream}) {
        check_stop();  // each step may block for a control call timeout on a dead camera
        (this->*step)();
    }
}

AravisSession::~AravisSession() {
    if (stream_) {
        // Before the stream goes: Aravis warns that a stream finalized while emitting
        // signals may deadlock. Emission holds the stream's lock, so none is running after.
        arv_stream_set_emit_signals(stream_.get(), FALSE);
        if (new_buffer_handler_ != 0)
            g_signal_handler_disconnect(stream_.get(), new_buffer_handler_);
    }
    if (lost_handler_ != 0) g_signal_handler_disconnect(device_.get(), lost_handler_);
    if (!lost_ && camera_) {
        GErrorSlot err;
        arv_camera_stop_acquisition(camera_.get(), err.out());
    }
}

void AravisSession::check_stop() const {
    if (stop_.stop_requested()) fail("stopped while opening");
}

void AravisSession::notify_buffer() {
    { std::lock_guard lock(ready_mutex_); }  // a grab() between its check and its wait sees it
    ready_.notify_all();
}

void AravisSession::fail(const std::string& what, bool config_fault) const {
    throw AravisError("camera " + config_.name + " (device_id " + config_.device_id + "): " + what,
                      config_fault);
}

void AravisSession::open_device() {
    // Aravis parses the camera's GenICam XML while opening, and that parse is
    // not safe on several threads at once (seen as corrupt DOM nodes and heap
    // corruption with four cameras opening together): one open at a time.
    static std::mutex open_mutex;
    std::lock_guard open_lock(open_mutex);
    // The wait may have outlasted a stop request; each open of a dead camera blocks
    // for its control timeout, so cameras queued behind it must not open after stop.
    check_stop();
    GErrorSlot err;
    if (is_ipv4(config_.device_id)) {
        // By address: no discovery, no broadcast.
        GObjectPtr<GInetAddress> dev(g_inet_address_new_from_string(config_.device_id.c_str()));
        GObjectPtr<GInetAddress> local(
            g_inet_address_new_from_string(local_address_for(config_.device_id).c_str()));
        device_.reset(arv_gv_device_new(local.get(), dev.get(), err.out()));
    } else {
        // An Aravis id or serial number: Aravis looks it up (may broadcast; only
        // allowed with discovery = true, checked by the factory).
        device_.reset(arv_open_device(config_.device_id.c_str(), err.out()));
    }
    if (!device_) fail("cannot open: " + err.message());
    camera_.reset(arv_camera_new_with_device(device_.get(), err.out()));
    if (!camera_) fail("cannot use as a camera: " + err.message());
    if (ARV_IS_GV_DEVICE(device_.get())) {
        lost_handler_ = g_signal_connect(device_.get(), "control-lost", G_CALLBACK(on_control_lost),
                                         const_cast<std::function<void()>*>(&on_lost_));
    }
    const char* model = arv_camera_get_model_name(camera_.get(), err.out());
    const char* serial = arv_camera_get_device_serial_number(camera_.get(), err.out());
    description_ = std::string(model ? model : "?") + " " + (serial ? serial : "?") + " (" +
                   config_.device_id + ")";
}

void AravisSession::configure_format() {
    GErrorSlot err;
    guint n = 0;
    const char** offered =
        arv_camera_dup_available_pixel_formats_as_strings(camera_.get(), &n, err.out());
    throw_if(err, "camera " + config_.name + ": cannot read its pixel formats");
    std::vector<std::string> names(offered, offered + n);
    g_free(offered);
    if (std::find(names.begin(), names.end(), format_) == names.end()) {
        std::string list;
        for (const auto& f : names)
            list += (list.empty() ? "" : ", ") + f;
        fail("pixel_format = " + format_ + " is not offered by this camera; it offers " + list +
                 " (firegimbal accepts Mono8, RGB8, BayerRG8, BayerGR8, BayerGB8, BayerBG8)",
             true);
    }
    arv_camera_set_pixel_format_from_string(camera_.get(), format_.c_str(), err.out());
    throw_if(err, "camera " + config_.name + ": setting pixel_format = " + format_);
    pixel_format_ = arv_camera_get_pixel_format(camera_.get(), err.out());
    throw_if(err, "camera " + config_.name + ": reading pixel_format back");
}

void AravisSession::configure_region() {
    GErrorSlot err;
    gint sw = 0, sh = 0;
    arv_camera_get_sensor_size(camera_.get(), &sw, &sh, err.out());
    throw_if(err, "camera " + config_.name + ": cannot read the sensor size");
    const auto c = config_;
    if (c.offset_x + c.width > static_cast<std::uint32_t>(sw) ||
        c.offset_y + c.height > static_cast<std::uint32_t>(sh)) {
        fail("region " + std::to_string(c.width) + "x" + std::to_string(c.height) + "+" +
                 std::to_string(c.offset_x) + "+" + std::to_string(c.offset_y) +
                 " does not fit the sensor " + std::to_string(sw) + "x" + std::to_string(sh),
             true);
    }
    arv_camera_set_region(camera_.get(), 0, 0, static_cast<gint>(c.width),
                          static_cast<gint>(c.height), err.out());
    if (!err)
        arv_camera_set_region(camera_.get(), static_cast<gint>(c.offset_x),
                              static_cast<gint>(c.offset_y), static_cast<gint>(c.width),
                              static_cast<gint>(c.height), err.out());
    throw_if(err, "camera " + config_.name + ": setting the region");
    gint x = 0, y = 0, w = 0, h = 0;
    arv_camera_get_region(camera_.get(), &x, &y, &w, &h, err.out());
    throw_if(err, "camera " + config_.name + ": reading the region back");
    if (static_cast<std::uint32_t>(w) != c.width || static_cast<std::uint32_t>(h) != c.height)
        fail("the camera set the region to " + std::to_string(w) + "x" + std::to_string(h) +
                 " instead of " + std::to_string(c.width) + "x" + std::to_string(c.height),
             true);
}

void AravisSession::configure_exposure_gain() {
    GErrorSlot err;
    ArvCamera* cam = camera_.get();
    const bool exp_auto = arv_camera_is_exposure_auto_available(cam, err.out());
    if (config_.exposure_auto != CameraAuto::Off && !exp_auto)
        fail("exposure_auto is set but the camera has no automatic exposure; use off", true);
    if (exp_auto)
        arv_camera_set_exposure_time_auto(cam, arv_auto(config_.exposure_auto), err.out());
    throw_if(err, "camera " + config_.name + ": setting exposure_auto");
    if (config_.exposure_auto == CameraAuto::Off)
        arv_camera_set_exposure_time(cam, config_.exposure_us, err.out());
    throw_if(err, "camera " + config_.name + ": setting exposure_us");
    const bool gain_auto = arv_camera_is_gain_auto_available(cam, err.out());
    if (config_.gain_auto != CameraAuto::Off && !gain_auto)
        fail("gain_auto is set but the camera has no automatic gain; use off", true);
    if (gain_auto) arv_camera_set_gain_auto(cam, arv_auto(config_.gain_auto), err.out());
    throw_if(err, "camera " + config_.name + ": setting gain_auto");
    if (config_.gain_auto == CameraAuto::Off) arv_camera_set_gain(cam, config_.gain, err.out());
    throw_if(err, "camera " + config_.name + ": setting gain");
}

void AravisSession::configure_transport() {
    GErrorSlot err;
    ArvCamera* cam = camera_.get();
    arv_camera_set_acquisition_mode(cam, ARV_ACQUISITION_MODE_CONTINUOUS, err.out());
    throw_if(err, "camera " + config_.name + ": setting AcquisitionMode = Continuous");
    // TriggerSelector = FrameStart, TriggerMode = On, TriggerSource = Software.
    arv_camera_set_trigger(cam, "Software", err.out());
    throw_if(err,
             "camera " + config_.name + ": setting TriggerMode = On, TriggerSource = Software");
    if (arv_camera_is_gv_device(cam)) {
        // Explicit: automatic negotiation fails on some cameras (and on the fake).
        arv_camera_gv_set_packet_size(cam, static_cast<gint>(config_.packet_size), err.out());
        throw_if(err, "camera " + config_.name + ": setting packet_size");
    }
    payload_ = arv_camera_get_payload(cam, err.out());
    throw_if(err, "camera " + config_.name + ": reading the payload size");
}

void AravisSession::start_stream() {
    GErrorSlot err;
    stream_.reset(arv_camera_create_stream(camera_.get(), nullptr, nullptr, err.out()));
    if (!stream_) fail("cannot create the stream: " + err.message());
    new_buffer_handler_ =
        g_signal_connect(stream_.get(), "new-buffer", G_CALLBACK(on_new_buffer), this);
    arv_stream_set_emit_signals(stream_.get(), TRUE);
    for (int i = 0; i < config_.stream_buffers; ++i)
        push_new_buffer();
    arv_camera_start_acquisition(camera_.get(), err.out());
    throw_if(err, "camera " + config_.name + ": starting acquisition");
    // The first frame after stream start is sometimes lost: a warm-up trigger.
    (void)grab(false, std::chrono::milliseconds(config_.frame_timeout_ms));
}

void AravisSession::push_new_buffer() {
    std::vector<std::uint8_t> data = pool_->take_bytes(payload_);
    ArvBuffer* b = arv_buffer_new_full(payload_, data.data(), nullptr, nullptr);
    storage_.emplace(b, std::move(data));
    arv_stream_push_buffer(stream_.get(), b);  // the stream owns the reference now
}

// The image part of the buffer as the camera laid it out (its rows may be padded).
ImageRows AravisSession::image_rows(ArvBuffer* b) const {
    ImageRows r;
    r.width = static_cast<std::uint32_t>(std::max(0, arv_buffer_get_image_width(b)));
    r.height = static_cast<std::uint32_t>(std::max(0, arv_buffer_get_image_height(b)));
    r.bytes_per_pixel = ARV_PIXEL_FORMAT_BIT_PER_PIXEL(arv_buffer_get_image_pixel_format(b)) / 8;
    gint x_padding = 0;
    gint y_padding = 0;
    arv_buffer_get_image_padding(b, &x_padding, &y_padding);
    r.row_padding = static_cast<std::size_t>(std::max(0, x_padding));
    return r;
}

bool AravisSession::check_buffer(ArvBuffer* b, std::string& problem) const {
    const ArvBufferStatus status = arv_buffer_get_status(b);
    if (status != ARV_BUFFER_STATUS_SUCCESS) {
        problem = "frame status " + std::to_string(static_cast<int>(status)) + " (not success)";
        return false;
    }
    size_t size = 0;  // the image part only: not the leader, chunks or PayloadSize rounding
    arv_buffer_get_image_data(b, &size);
    const ImageRows r = image_rows(b);
    if (r.width != config_.width || r.height != config_.height || size < image_span_bytes(r)) {
        problem = "frame is " + std::to_string(r.width) + "x" + std::to_string(r.height) + ", " +
                  std::to_string(size) + " image bytes (" + std::to_string(r.row_padding) +
                  " padding per row); expected " + std::to_string(config_.width) + "x" +
                  std::to_string(config_.height) + ", at least " +
                  std::to_string(image_span_bytes(r));
        return false;
    }
    if (arv_buffer_get_image_pixel_format(b) != pixel_format_) {
        problem = "frame pixel format " + std::to_string(arv_buffer_get_image_pixel_format(b)) +
                  " is not " + format_;
        return false;
    }
    return true;
}

void AravisSession::take_pixels(ArvBuffer* b, Grab& g) {
    auto it = storage_.find(b);
    std::vector<std::uint8_t>& data = it->second;
    size_t size = 0;
    const auto* image = static_cast<const std::uint8_t*>(arv_buffer_get_image_data(b, &size));
    const ImageRows rows = image_rows(b);
    // The image part moves to the front as packed rows (check_buffer made sure it fits).
    if (auto problem = pack_image_rows(data, static_cast<std::size_t>(image - data.data()), rows)) {
        g.outcome = Outcome::Incomplete;
        g.problem = *problem;
        arv_stream_push_buffer(stream_.get(), b);
        return;
    }
    if (const auto pattern = bayer_pattern(format_)) {
        g.pixels = pool_->take(std::size_t{config_.width} * config_.height * 3);
        debayer_bilinear(data.data(), config_.width, config_.height, *pattern, g.pixels.bytes());
        arv_stream_push_buffer(stream_.get(), b);  // converted: the mosaic buffer is reused
        return;
    }
    // Owned hand-over: the vector leaves with the frame, a pool buffer replaces it.
    data.resize(rows.packed_bytes());  // the encoder takes exactly width x height x channels
    g.pixels = pool_->adopt(std::move(data));
    storage_.erase(it);
    g_object_unref(b);  // preallocated: Aravis does not free the (moved) data
    push_new_buffer();
}

// Waits for the next filled buffer, woken by the stream thread's new-buffer signal or
// the stop token (never a sleep): nullptr at the timeout or the stop.
ArvBuffer* AravisSession::wait_for_buffer(std::chrono::milliseconds timeout) {
    ArvStream* s = stream_.get();
    ArvBuffer* b = nullptr;
    std::unique_lock lock(ready_mutex_);
    ready_.wait_for(lock, stop_, timeout,
                    [&] { return (b = arv_stream_try_pop_buffer(s)) != nullptr; });
    return b;
}

AravisSession::Grab AravisSession::grab(bool keep, std::chrono::milliseconds timeout) {
    Grab g;
    ArvStream* s = stream_.get();
    while (ArvBuffer* late =
               arv_stream_try_pop_buffer(s)) {  // answers to earlier, timed-out triggers
        ++g.stale;
        arv_stream_push_buffer(s, late);
    }
    GErrorSlot err;
    arv_camera_software_trigger(camera_.get(), err.out());
    if (err) {
        g.outcome = Outcome::ControlError;
        g.problem = "software trigger failed: " + err.message();
        return g;
    }
    ArvBuffer* b = wait_for_buffer(timeout);
    if (b == nullptr) {
        g.outcome = Outcome::Timeout;
        g.problem = stop_.stop_requested()
                        ? "stopped"
                        : "no frame within " + std::to_string(timeout.count()) + " ms";
        return g;
    }
    if (!check_buffer(b, g.problem)) {
        arv_stream_push_buffer(s, b);
        g.outcome = Outcome::Incomplete;
        return g;
    }
    g.outcome = Outcome::Ok;
    if (keep) {
        take_pixels(b, g);
    } else {
        arv_stream_push_buffer(s, b);
    }
    return g;
}

}  // namespace fg
