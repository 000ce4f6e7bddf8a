// CommitOrder: each camera's frames commit in the order they were taken, cameras apart.

#include "core/commit_order.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace fg {
namespace {

TEST(CommitOrder, TicketsAreTakenInOrderPerCamera) {
    CommitOrder o;
    EXPECT_EQ(o.take("RGB"), 0u);
    EXPECT_EQ(o.take("RGB"), 1u);
    EXPECT_EQ(o.take("NIR"), 0u) << "each camera counts its own";
    EXPECT_EQ(o.take("RGB"), 2u);
}

TEST(CommitOrder, ALaterTicketWaitsUntilEveryEarlierOneIsDone) {
    CommitOrder o;
    const auto first = o.take("RGB");
    const auto second = o.take("RGB");
    EXPECT_TRUE(o.is_turn("RGB", first));
    EXPECT_FALSE(o.is_turn("RGB", second)) << "encoded first or not, it commits second";
    o.done("RGB", first);
    EXPECT_TRUE(o.is_turn("RGB", second));
    EXPECT_FALSE(o.is_turn("RGB", first));
}

TEST(CommitOrder, OneCamerasTurnDoesNotHoldAnother) {
    CommitOrder o;
    o.take("RGB");
    const auto nir = o.take("NIR");
    EXPECT_TRUE(o.is_turn("NIR", nir)) << "RGB's frame in progress does not hold NIR's";
    EXPECT_FALSE(o.is_turn("ACR", 0)) << "a camera with no ticket taken has no turn";
}

TEST(CommitOrder, ATicketDoneOutOfItsTurnIsRefusedAndChangesNothing) {
    CommitOrder o;
    const auto first = o.take("RGB");
    const auto second = o.take("RGB");
    EXPECT_THROW(o.done("RGB", second), std::logic_error);
    EXPECT_TRUE(o.is_turn("RGB", first));
    EXPECT_THROW(o.done("NIR", 0), std::logic_error);
}

}  // namespace
}  // namespace fg
