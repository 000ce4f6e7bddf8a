// fg-soak's pure parts for the credentials, read-only and deleted-root faults (tools/soak;
// docs/reliability.md, Soak): their place in the schedule, the reconciliation of the
// images the soak deletes itself, what Status must show of each, and the report's counts.
#include <gtest/gtest.h>

#include <set>

#include "tools/soak/fault_evidence.hpp"
#include "tools/soak/fault_schedule.hpp"
#include "tools/soak/reconcile.hpp"
#include "tools/soak/soak_report.hpp"

namespace fg::soak {
namespace {

using nlohmann::json;

const std::set<FaultKind> kNewKinds{FaultKind::CredentialsRevoked, FaultKind::StorageReadOnly,
                                    FaultKind::RootDeleted};

TEST(FaultSchedule, TheCredentialsReadOnlyAndDeletedRootFaultsAreInEveryDefaultRound) {
    const ScheduleSettings s;
    const auto plan = plan_faults(5, s, s.kinds.size() * 2);
    for (std::size_t round = 0; round < 2; ++round) {
        std::set<FaultKind> seen;
        for (std::size_t i = 0; i < s.kinds.size(); ++i)
            if (kNewKinds.contains(plan[round * s.kinds.size() + i].kind))
                seen.insert(plan[round * s.kinds.size() + i].kind);
        EXPECT_EQ(seen, kNewKinds) << "round " << round;
    }
}

TEST(FaultSchedule, TheNewKindsAreNamedAsTheFaultsFlagAndTheReportSpellThem) {
    const auto kinds = parse_fault_list("credentials_revoked,storage_readonly,root_deleted");
    EXPECT_EQ(std::set<FaultKind>(kinds.begin(), kinds.end()), kNewKinds);
    EXPECT_EQ(fault_name(FaultKind::StorageReadOnly), "storage_readonly");
}

TEST(Reconcile, AnImageDeletedWithTheRootBeforeItsCamEventIsStillOwedIt) {
    const std::set<std::string> files{"T01/RGB/1.jxl", "T01/RGB/2.jxl"};
    const SoakDeletions deleted{{}, {"T01/RGB/2.jxl"}, {"T01/RGB/2.jxl"}};
    const auto lost = reconcile({"T01/RGB/1.jxl"}, files, 0, deleted);
    EXPECT_FALSE(lost.ok) << "a deletion must not excuse a lost CamEvent: " << lost.verdict;
    EXPECT_EQ(lost.files_without_event, std::vector<std::string>{"T01/RGB/2.jxl"});
    EXPECT_TRUE(reconcile({"T01/RGB/1.jxl"}, files, 1, deleted).ok)
        << "unless the daemon counted its drop";
}

TEST(Reconcile, ACamEventOfAnImageTheSoakDeletedNamesASavedFileAndTheDeletionsAreCounted) {
    const std::set<std::string> files{"T01/RGB/1.jxl", "T01/RGB/2.jxl", "T01/NIR/3.jxl"};
    const SoakDeletions deleted{
        {"T01/RGB/1.jxl"}, {"T01/RGB/2.jxl", "T01/NIR/3.jxl"}, {"T01/NIR/3.jxl"}};
    const auto r =
        reconcile({"T01/RGB/1.jxl", "T01/RGB/2.jxl", "T01/NIR/3.jxl"}, files, 0, deleted);
    EXPECT_TRUE(r.ok) << r.verdict;
    EXPECT_EQ(r.deleted_pruned, 1u);
    EXPECT_EQ(r.deleted_with_root, 2u);
    EXPECT_EQ(r.deleted_unannounced, 1u);
    EXPECT_NE(r.verdict.find("2 with the root"), std::string::npos) << r.verdict;
}

TEST(Reconcile, AnImageTheSoakDeletedButNeverListedAsSavedFails) {
    // Its CamEvent would otherwise name "no saved file" or, worse, vanish from both sides.
    const auto r = reconcile({"T01/RGB/1.jxl"}, {"T01/RGB/1.jxl"}, 0,
                             SoakDeletions{{}, {"T01/RGB/7.jxl"}, {}});
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.verdict.find("T01/RGB/7.jxl"), std::string::npos) << r.verdict;
}

json status_with_broker(bool connected, int failed, const json& last_error) {
    return {{"broker",
             {{"connected", connected}, {"failed_connects", failed}, {"last_error", last_error}}}};
}

TEST(FaultEvidence, ARefusedLoginShowsOnlyConnectedAgainWithMoreFailedConnectsAndTheReason) {
    const json refused =
        "cannot connect to tcp://127.0.0.1:1: Paho error 5 (refused: not authorized)";
    EXPECT_TRUE(shows_refused_login(status_with_broker(true, 3, refused), 2));
    EXPECT_FALSE(shows_refused_login(status_with_broker(false, 3, refused), 2)) << "not back";
    EXPECT_FALSE(shows_refused_login(status_with_broker(true, 2, refused), 2))
        << "no new failed connect: an old refusal";
    EXPECT_FALSE(shows_refused_login(status_with_broker(true, 3, "connection lost"), 2));
    EXPECT_FALSE(shows_refused_login(status_with_broker(true, 3, nullptr), 2));
    EXPECT_FALSE(shows_refused_login(json::object(), -1)) << "no broker object";
}

TEST(FaultEvidence, RefusedLoginsCountsTheDaemonsRefusalLinesOnly) {
    const std::string refusal =
        "warning MQTT: cannot connect to tcp://127.0.0.1:1883: MQTT error [5]: CONNACK return "
        "code (refused: not authorized) (attempt ";
    EXPECT_EQ(refused_logins(""), 0u);
    EXPECT_EQ(refused_logins("info MQTT: connected\nwarning MQTT: cannot connect to x: "
                             "connection refused (attempt 1)\n"),
              0u);
    EXPECT_EQ(refused_logins(refusal + "1); retrying\n" + refusal + "2); retrying\n"), 2u);
}

TEST(FaultEvidence, FailedConnectsIsZeroBeforeTheFirstStatus) {
    EXPECT_EQ(failed_connects(json()), 0);
    EXPECT_EQ(failed_connects(status_with_broker(true, 4, nullptr)), 4);
}

TEST(FaultEvidence, OnlyTheReadOnlyHoldShowsTheReadOnlyFault) {
    EXPECT_TRUE(shows_read_only_hold({{"capture_held", "storage read-only"}}));
    EXPECT_FALSE(shows_read_only_hold({{"capture_held", "disk full"}}));
    EXPECT_FALSE(shows_read_only_hold({{"capture_held", nullptr}}));
    EXPECT_FALSE(shows_read_only_hold(json()));
}

TEST(SoakReportFormat, TheReportCountsTheImagesTheSoakDeleted) {
    SoakReport r;
    r.reconciliation =
        reconcile({"T01/RGB/1.jxl", "T01/RGB/2.jxl"}, {"T01/RGB/1.jxl", "T01/RGB/2.jxl"}, 0,
                  SoakDeletions{{"T01/RGB/1.jxl"}, {"T01/RGB/2.jxl"}, {"T01/RGB/2.jxl"}});
    const std::string md = to_markdown(r);
    EXPECT_NE(
        md.find(
            "1 as fetched by the station, 1 with the root (1 of these before their CamEvent came)"),
        std::string::npos)
        << md;
    const auto j = to_json(r);
    EXPECT_EQ(j["deleted_pruned"], 1);
    EXPECT_EQ(j["deleted_with_root"], 1);
    EXPECT_EQ(j["deleted_unannounced"], 1);
}

}  // namespace
}  // namespace fg::soak
