#pragma once
// fg-soak: what a daemon's open descriptors are, so a soak that finds them rising can say
// which ones. Pure: link targets in, text out.

#include <string>
#include <string_view>
#include <vector>

namespace fg::soak {

/// A /proc/<pid>/fd link target without its inode: "socket:[123]" is "socket",
/// "pipe:[9]" is "pipe"; a path or "anon_inode:[eventfd]" is itself.
std::string descriptor_kind(std::string_view link_target);

/// The descriptors of `later` that `base` does not have, counted as a multiset of kinds:
/// "socket x2, /disk/images/.outbox/outbox.journal"; "" when there are none.
std::string descriptors_beyond(std::vector<std::string> base, std::vector<std::string> later);

}  // namespace fg::soak
