#include "io/thread_name.hpp"

#include <pthread.h>

#include <string>

namespace fg {

void name_this_thread(std::string_view name) {
    // The kernel's limit is 16 bytes with the terminating NUL.
    const std::string cut(name.substr(0, 15));
    ::pthread_setname_np(::pthread_self(), cut.c_str());
}

}  // namespace fg
