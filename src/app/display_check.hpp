#pragma once
// Whether an X display can be opened, asked before --display touches OpenCV:
// Debian's highgui uses Qt, which aborts the whole process when it has no
// display. Kept apart from display.cpp because Xlib's macros (None, Status,
// Bool) collide with ordinary C++ names.

#include <string>

namespace fg {

/// "" when the X display named by $DISPLAY opens (it is closed again at once);
/// otherwise why not, naming $DISPLAY's value.
std::string check_x_display();

}  // namespace fg
