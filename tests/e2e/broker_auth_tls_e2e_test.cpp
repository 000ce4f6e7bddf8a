// Black-box: the real `firegimbal --sim` against a mosquitto that demands a
// login (password_file + a per-tower ACL) or TLS (a CA, server and client
// certificates made here with the openssl CLI).
//
// - right credentials work; wrong ones are logged every time they are refused
//   and show in the Status of the next successful connection (the password
//   file is re-read on every attempt, so fixing it needs no restart);
// - the ACL keeps a tower inside GGS/FWT/<its name>/#;
// - TLS works with the right CA (and a client certificate); a wrong CA or a
//   host name the certificate does not carry fails with a clear error.

#include <gtest/gtest.h>

#include <filesystem>
#include <utility>

#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

void run(const std::vector<std::string>& argv, const fs::path& log) {
    auto p = Process::spawn(argv, log);
    ASSERT_EQ(p.wait_exit(30s), 0) << read_file(log);
}

// A CA and certificates signed by it, made with the openssl CLI.
struct Pki {
    explicit Pki(const fs::path& d) : dir(d) {}
    fs::path dir;
    fs::path log() const { return dir / "openssl.log"; }

    void make_ca(const std::string& name) {
        run({"/usr/bin/openssl", "req", "-x509", "-newkey", "ec", "-pkeyopt",
             "ec_paramgen_curve:prime256v1", "-nodes", "-days", "2", "-subj", "/CN=" + name,
             "-keyout", (dir / (name + ".key")).string(), "-out", (dir / (name + ".crt")).string()},
            log());
    }
    // A certificate for `cn` with subjectAltName `san`, signed by `ca`.
    void make_cert(const std::string& name, const std::string& cn, const std::string& san,
                   const std::string& ca) {
        const std::string base = (dir / name).string();
        run({"/usr/bin/openssl", "req", "-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1",
             "-nodes", "-subj", "/CN=" + cn, "-keyout", base + ".key", "-out", base + ".csr"},
            log());
        write_file(dir / (name + ".ext"), "subjectAltName=" + san + "\n");
        run({"/usr/bin/openssl", "x509", "-req", "-in", base + ".csr", "-CA",
             (dir / (ca + ".crt")).string(), "-CAkey", (dir / (ca + ".key")).string(),
             "-CAcreateserial", "-days", "2", "-extfile", base + ".ext", "-out", base + ".crt"},
            log());
    }
    std::string crt(const std::string& name) const { return (dir / (name + ".crt")).string(); }
    std::string key(const std::string& name) const { return (dir / (name + ".key")).string(); }
};

// One small camera, a cycle a second, fast reconnects; `mqtt` says which
// broker and how to log in.
class Tower : public TowerUnderTest {
  public:
    using TowerUnderTest::TowerUnderTest;

    void write_config(const std::vector<std::pair<std::string, std::string>>& mqtt) {
        config() = TowerConfig::simulated(storage(), "")
                       .set("capture", "interval_s", 1LL)
                       .set("capture", "trigger_spacing_ms", 0LL)
                       .set("mqtt", "reconnect_min_s", 0.2)
                       .remove("sim", "slew_deg_s")
                       .remove("sim", "accel_deg_s2")
                       .set("sim", "settle_ms", 20LL)
                       .cameras({"RGB"}, 64, 48);
        for (const auto& [key, value] : mqtt)
            config().set("mqtt", key, value);
    }
    void start() { TowerUnderTest::start(Launch().quiet()); }
};

TEST(BrokerAuth, WrongPasswordIsReportedEachTimeAndInTheNextStatusRightOneWorks) {
    TempDir dir("fg-e2e-auth");
    const fs::path passwords = dir.path() / "passwd";
    Mosquitto::add_password(passwords, "T01", "right-pw");
    Mosquitto::add_password(passwords, "station", "station-pw");
    write_file(dir.path() / "acl",
               "user T01\ntopic readwrite GGS/FWT/T01/#\n"
               "user station\ntopic readwrite GGS/FWT/#\n");
    Mosquitto broker(
        Mosquitto::Options{.persistence = false,
                           .allow_anonymous = false,
                           .extra_config = {"password_file " + passwords.string(),
                                            "acl_file " + (dir.path() / "acl").string()}});
    broker.start();
    MqttProbe station;
    station.set_credentials("station", "station-pw");
    station.connect(broker.uri());
    station.subscribe("GGS/FWT/#");

    const fs::path pw = dir.path() / "tower.pw";
    write_file(pw, "wrong-pw\n");
    Tower tower(dir.path());
    tower.write_config(
        {{"uri", broker.uri()}, {"username", "T01"}, {"password_file", pw.string()}});
    tower.start();
    // Refused again and again: logged every time, not only the first.
    // mosquitto 2.0 answers a wrong password with "not authorized" (CONNACK 5).
    ASSERT_TRUE(tower.log_shows("not authorized) (attempt 2)")) << tower.log();

    write_file(pw, "right-pw\n");  // re-read on the next attempt
    auto status = wait_status(
        station, [](const Json& j) { return j.at("broker").at("connected") == true; }, 20s);
    ASSERT_TRUE(status) << tower.log();
    const auto b = status->at("broker");
    EXPECT_NE(b.at("last_error").get<std::string>().find("refused: not authorized"),
              std::string::npos)
        << b;
    EXPECT_GE(b.at("failed_connects").get<int>(), 2);
    EXPECT_TRUE(b.at("last_error_at").is_number());
    EXPECT_TRUE(station.wait_for(MqttProbe::on_topic(topic("CamEvent")), 30s)) << tower.log();
    tower.stop();

    // The ACL: T01's login cannot publish into another tower's topics. The
    // allowed publish after it arrives; the denied one before it never does.
    MqttProbe as_tower;
    as_tower.set_credentials("T01", "right-pw");
    as_tower.connect(broker.uri());
    as_tower.publish("GGS/FWT/T02/ControlCode", "1");
    as_tower.publish(topic("AclCheck"), "x");
    ASSERT_TRUE(station.wait_for(MqttProbe::on_topic(topic("AclCheck")), 5s));
    for (const auto& m : station.messages())
        EXPECT_NE(m.topic, "GGS/FWT/T02/ControlCode");
}

class BrokerTls : public ::testing::Test {
  protected:
    void SetUp() override {
        pki_.make_ca("ca");
        pki_.make_ca("other-ca");
        pki_.make_cert("server", "localhost", "DNS:localhost", "ca");
        pki_.make_cert("client", "T01", "DNS:T01", "ca");
    }
    std::unique_ptr<Mosquitto> tls_broker(bool require_client_cert) {
        std::vector<std::string> lines = {"cafile " + pki_.crt("ca"),
                                          "certfile " + pki_.crt("server"),
                                          "keyfile " + pki_.key("server")};
        if (require_client_cert) lines.push_back("require_certificate true");
        auto b = std::make_unique<Mosquitto>(
            Mosquitto::Options{.persistence = false, .extra_config = lines});
        b->start();
        return b;
    }
    std::string uri(const Mosquitto& b, const std::string& host = "localhost") const {
        return "ssl://" + host + ":" + std::to_string(b.port());
    }

    TempDir dir_{"fg-e2e-tls"};
    Pki pki_{dir_.path()};
};

TEST_F(BrokerTls, ConnectsWithTheCaAndAClientCertificate) {
    auto broker = tls_broker(true);
    MqttProbe station;
    station.set_ca_file(pki_.crt("ca"));
    station.set_client_cert(pki_.crt("client"), pki_.key("client"));
    station.connect(uri(*broker));
    station.subscribe(topic("#"));

    Tower tower(dir_.path());
    tower.write_config({{"uri", uri(*broker)},
                        {"ca_file", pki_.crt("ca")},
                        {"cert_file", pki_.crt("client")},
                        {"key_file", pki_.key("client")}});
    tower.start();
    ASSERT_TRUE(station.wait_for(MqttProbe::message_is(topic("Availability"), "online"), 20s))
        << tower.log();
    EXPECT_TRUE(station.wait_for(MqttProbe::on_topic(topic("CamEvent")), 30s)) << tower.log();
    tower.stop();
}

// The tower tries `uri` trusting `ca`: every attempt fails, the log says why, it never connects.
void expect_tls_refused(const fs::path& dir, const std::string& uri, const std::string& ca,
                        const std::string& why) {
    Tower tower(dir);
    tower.write_config({{"uri", uri}, {"ca_file", ca}});
    tower.start();
    ASSERT_TRUE(tower.log_shows("cannot connect to " + uri)) << tower.log();
    EXPECT_TRUE(tower.log_shows("TLS: " + why)) << tower.log();
    EXPECT_EQ(count_of(tower.log(), "MQTT: connected"), 0u) << tower.log();
    tower.stop();
}

TEST_F(BrokerTls, AWrongCaFailsWithAClearError) {
    auto broker = tls_broker(false);
    expect_tls_refused(
        dir_.path(), uri(*broker), pki_.crt("other-ca"),
        "the broker's certificate is not trusted by ca_file '" + pki_.crt("other-ca") + "'");
}

TEST_F(BrokerTls, AHostNameTheCertificateDoesNotNameFails) {
    auto broker = tls_broker(false);
    // The certificate names `localhost` only; 127.0.0.1 reaches the same broker.
    expect_tls_refused(dir_.path(), uri(*broker, "127.0.0.1"), pki_.crt("ca"),
                       "the broker's certificate does not name host '127.0.0.1'");
}

TEST_F(BrokerTls, VerifyHostnameFalseAcceptsTheMismatchedName) {
    auto broker = tls_broker(false);
    Tower tower(dir_.path());
    tower.write_config({{"uri", uri(*broker, "127.0.0.1")},
                        {"ca_file", pki_.crt("ca")},
                        {"verify_hostname", "false"}});
    tower.start();
    EXPECT_TRUE(tower.log_shows("MQTT: connected")) << tower.log();
    tower.stop();
}

}  // namespace
}  // namespace fg::test
