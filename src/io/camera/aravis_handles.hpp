#pragma once
// RAII owners for the GLib/Aravis C handles the Aravis backend holds: every
// GObject (ArvCamera, ArvDevice, ArvStream, ArvBuffer) is unref'd by its
// owner, every GError freed. AravisError carries a failure out of the
// camera thread's open/configure code.

#include <arv.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace fg {

template <class T>
struct GObjectUnref {
    void operator()(T* p) const {
        if (p != nullptr) g_object_unref(p);
    }
};

/// An owned reference to a GObject.
template <class T>
using GObjectPtr = std::unique_ptr<T, GObjectUnref<T>>;

/// Collects a GError from a C call: `f(..., err.out())`; frees it on destruction.
class GErrorSlot {
  public:
    GErrorSlot() = default;
    ~GErrorSlot() { clear(); }
    GErrorSlot(const GErrorSlot&) = delete;
    GErrorSlot& operator=(const GErrorSlot&) = delete;

    GError** out() {
        clear();
        return &error_;
    }
    explicit operator bool() const { return error_ != nullptr; }
    std::string message() const { return error_ != nullptr ? error_->message : "no error"; }
    void clear() {
        if (error_ != nullptr) g_error_free(error_);
        error_ = nullptr;
    }

  private:
    GError* error_ = nullptr;
};

/// A camera that cannot be opened or configured. `config_fault` marks errors
/// that retrying cannot fix (a format or feature the camera lacks).
class AravisError : public std::runtime_error {
  public:
    AravisError(const std::string& what, bool config_fault = false)
        : std::runtime_error(what), config_fault_(config_fault) {}
    bool config_fault() const { return config_fault_; }

  private:
    bool config_fault_;
};

/// Throws AravisError("<what>: <GError message>") when the slot holds an error.
inline void throw_if(const GErrorSlot& err, const std::string& what) {
    if (err) throw AravisError(what + ": " + err.message());
}

}  // namespace fg
