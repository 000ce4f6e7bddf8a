#pragma once
// Per-camera commit turns for the encoder pool: several workers may encode one camera's
// frames at once, but each frame is saved (renamed into place and announced) in the order
// its worker took it off the queue, which is the order of the frames' names.
//
// Why the order matters: the start-up reconcile announces only files newer than the newest
// announced one (core/unannounced_files.hpp). Two of a camera's files renamed out of order,
// and a crash between their CamEvents, would leave the older one announced never.
//
// Why not one frame per camera at a time: an RGB frame costs three Mono8 frames, so one
// worker encoding the RGB camera's frames one after the other set the pace of the whole
// pool (docs/performance.md). Encoding is most of a frame's cost; the commit (the atomic
// write, the preview, the announcement) is what has to be in order.
//
// Pure logic, no locks: the encoder pool guards it with its mutex. Not thread-safe.

#include <cstdint>
#include <map>
#include <string>

namespace fg {

class CommitOrder {
  public:
    using Ticket = std::uint64_t;

    /// The camera's next ticket: take one per frame, in the order the frames are taken.
    Ticket take(const std::string& camera);
    /// Every earlier ticket of the camera is done: this one may commit now.
    bool is_turn(const std::string& camera, Ticket ticket) const;
    /// The turn's frame is saved or failed: the camera's next ticket may commit. Throws
    /// std::logic_error when `ticket` is not the camera's turn (a worker skipped its wait).
    void done(const std::string& camera, Ticket ticket);

  private:
    struct Turns {
        Ticket next_taken = 0;
        Ticket turn = 0;
    };
    std::map<std::string, Turns> cameras_;
};

}  // namespace fg
