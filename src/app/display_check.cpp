#include "app/display_check.hpp"

#include <X11/Xlib.h>

#include <cstdlib>
#include <memory>

namespace fg {

std::string check_x_display() {
    const char* name = std::getenv("DISPLAY");
    if (name == nullptr || *name == '\0') {
        return "no X display: DISPLAY is not set (run under X, or with xvfb-run)";
    }
    const std::unique_ptr<Display, int (*)(Display*)> display(XOpenDisplay(name), &XCloseDisplay);
    if (!display) return std::string("cannot open X display '") + name + "'";
    return {};
}

}  // namespace fg
