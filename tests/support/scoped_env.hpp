#pragma once
// Test support: sets (or unsets) an environment variable for the daemons a
// test starts, and restores the old value when the scope ends.

#include <cstdlib>
#include <optional>
#include <string>

namespace fg::test {

class ScopedEnv {
  public:
    /// Remembers the variable's value; set() changes it.
    explicit ScopedEnv(const char* name) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
    }
    /// value nullopt: unset it.
    ScopedEnv(const char* name, const std::optional<std::string>& value) : ScopedEnv(name) {
        set(value);
    }
    ~ScopedEnv() { set(old_); }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

    void set(const std::optional<std::string>& value) {
        if (value) {
            ::setenv(name_, value->c_str(), 1);
        } else {
            ::unsetenv(name_);
        }
    }

  private:
    const char* name_;
    std::optional<std::string> old_;
};

}  // namespace fg::test
