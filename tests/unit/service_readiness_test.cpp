// When READY=1 goes to systemd: every part answered once, or patience ran out.
#include "core/service_readiness.hpp"

#include <gtest/gtest.h>

#include "tests/support/fake_time.hpp"

namespace fg {
namespace {

using test::at;

TEST(ServiceReadiness, IsReadyOnlyOnceEveryPartHasAnswered) {
    ServiceReadiness r({"serial", "camera RGB", "camera NIR"}, at(0), Millis(30000));
    EXPECT_FALSE(r.take_ready(at(10)));
    r.answered("serial");
    r.answered("camera RGB");
    EXPECT_FALSE(r.take_ready(at(20)));
    r.answered("camera NIR");
    const auto silent = r.take_ready(at(30));
    ASSERT_TRUE(silent);
    EXPECT_TRUE(silent->empty());
}

TEST(ServiceReadiness, ReadinessIsTakenOnce) {
    ServiceReadiness r({"serial"}, at(0), Millis(1000));
    r.answered("serial");
    EXPECT_TRUE(r.take_ready(at(1)));
    EXPECT_FALSE(r.take_ready(at(2)));
    EXPECT_FALSE(r.take_ready(at(5000)));
    EXPECT_TRUE(r.reported());
    EXPECT_FALSE(r.deadline());
}

TEST(ServiceReadiness, AfterPatienceItIsReadyAndNamesThePartsThatNeverAnswered) {
    ServiceReadiness r({"serial", "camera RGB", "camera NIR"}, at(0), Millis(30000));
    r.answered("serial");
    ASSERT_TRUE(r.deadline());
    EXPECT_EQ(test::ms_of(*r.deadline()), 30000);
    EXPECT_FALSE(r.take_ready(at(29999)));
    const auto silent = r.take_ready(at(30000));
    ASSERT_TRUE(silent);
    EXPECT_EQ(*silent, (std::vector<std::string>{"camera NIR", "camera RGB"}));
}

TEST(ServiceReadiness, RepeatedAndUnknownAnswersChangeNothing) {
    ServiceReadiness r({"serial", "camera RGB"}, at(0), Millis(1000));
    r.answered("serial");
    r.answered("serial");
    r.answered("camera XYZ");
    EXPECT_FALSE(r.take_ready(at(1)));
}

TEST(ServiceReadiness, WithNothingToWaitForItIsReadyAtOnce) {
    ServiceReadiness r({}, at(0), Millis(1000));
    const auto silent = r.take_ready(at(0));
    ASSERT_TRUE(silent);
    EXPECT_TRUE(silent->empty());
}

}  // namespace
}  // namespace fg
