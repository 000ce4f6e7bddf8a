#pragma once
// File names that never repeat (issue 10 item 5): a camera's next image is named
// max(now_ms, last_name_ms + 1), so names are unique and strictly increasing per
// camera even when the wall clock steps back, and a CamEvent id
// ("<tower>/<CAMERA>/<ms>.jxl") is never used twice, even after retention
// deleted the older file of that name. The last name of each camera is seeded
// at start-up from what was persisted (the outbox journal's per-camera `M`
// watermark, which survives the files, and the newest file on disk).
//
// Pure; the control thread owns it.

#include <map>
#include <string>

#include "core/time.hpp"

namespace fg {

class FileNamer {
  public:
    /// `camera`'s newest name is at least `last_ms` (start-up seeds; keeps the larger).
    void seed(const std::string& camera, UnixMs last_ms);
    /// The name for `camera`'s next file when the clock reads `now_ms`; remembers it.
    UnixMs next(const std::string& camera, UnixMs now_ms);
    /// The newest name given or seeded for `camera`; 0 when none.
    UnixMs last(const std::string& camera) const;

  private:
    std::map<std::string, UnixMs> last_;
};

}  // namespace fg
