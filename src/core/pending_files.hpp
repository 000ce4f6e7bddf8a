#pragma once
// Which saved files still owe the station something: a CamEvent in the outbox, image
// chunks in the image lane (issue 14), or both. Storage retention keeps such files
// longest; it must hear "pending" when the first of the two starts and "free" only when
// the last one ends, whatever order they end in. Pure: the daemon forwards the changes.

#include <string>
#include <unordered_map>

namespace fg {

class PendingFiles {
  public:
    /// One more reason to keep `file`. True when it was not pending before.
    bool hold(const std::string& file);
    /// One reason fewer. True when it is no longer pending (an unknown file: false).
    bool release(const std::string& file);
    bool pending(const std::string& file) const { return holds_.count(file) != 0; }
    std::size_t size() const { return holds_.size(); }

  private:
    std::unordered_map<std::string, int> holds_;
};

}  // namespace fg
