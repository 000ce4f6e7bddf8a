#pragma once
// Test support: a private network namespace for tests that use Aravis (the
// network rule: Aravis traffic, and any discovery broadcast, never leaves the
// test). Must run before the process starts any thread: unshare() moves only
// the calling thread, and child processes (fake cameras, the daemon,
// mosquitto) inherit the namespace from it.

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace fg::test {

/// unshare(CLONE_NEWNET), bring lo up, add each address as /8 on lo
/// (fake cameras need an address of their own each). Needs root (CAP_SYS_ADMIN
/// and CAP_NET_ADMIN). Throws std::runtime_error saying what failed.
void enter_private_netns(const std::vector<std::string>& addresses);

/// A gtest environment that enters the namespace in SetUp (before any test,
/// on the main thread). Register with ::testing::AddGlobalTestEnvironment.
class NetNamespaceEnvironment : public ::testing::Environment {
  public:
    explicit NetNamespaceEnvironment(std::vector<std::string> addresses)
        : addresses_(std::move(addresses)) {}
    void SetUp() override;

  private:
    std::vector<std::string> addresses_;
};

}  // namespace fg::test
