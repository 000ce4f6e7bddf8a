#pragma once
// Names the calling thread (what `top -H`, `ps -T`, perf and /proc/<pid>/task/*/comm show),
// so a tower's CPU can be split by role without a debugger: fg-encode-0, fg-cam-RGB, ...
// Linux keeps 15 bytes; a longer name is cut there. Best effort: a failure changes nothing
// else, as a thread's name is only for people and tools looking at it.
// Threads: any; it names the thread that calls it.

#include <string_view>

namespace fg {

void name_this_thread(std::string_view name);

}  // namespace fg
