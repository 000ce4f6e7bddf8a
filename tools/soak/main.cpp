// fg-soak: the accelerated soak of docs/reliability.md ("Soak"). Not installed: built
// for `make soak` and the tests only.

#include <fstream>
#include <iostream>
#include <random>

#include "tests/support/net_namespace.hpp"
#include "tests/support/private_tmpfs.hpp"
#include "tools/soak/soak_options.hpp"
#include "tools/soak/soak_parts.hpp"
#include "tools/soak/soak_run.hpp"

int main(int argc, char** argv) {
    using namespace fg::soak;
    SoakOptions opt;
    try {
        opt = parse_soak_args(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const std::exception& e) {
        std::cerr << "fg-soak: " << e.what() << "\n";
        return 2;
    }
    if (opt.help) {
        std::cout << soak_usage();
        return 0;
    }
    const std::uint64_t seed = opt.seed ? *opt.seed : std::random_device{}();
    std::cout << "fg-soak: seed " << seed << " (run it again: --seed " << seed << "), duration "
              << opt.duration.count() << " s" << std::endl;
    SoakReport report;
    try {
        // Before any thread: unshare() moves only the calling thread.
        fg::test::enter_private_mount_namespace();
        // Everything of the soak (mosquitto, the daemon, the fake GigE camera) on the
        // loopback of a namespace of its own: no Aravis packet, no discovery leaves it.
        fg::test::enter_private_netns({kGigeAddress});
        report = SoakRun(opt, seed).run();
    } catch (const std::exception& e) {
        std::cerr << "fg-soak: setup failed: " << e.what() << "\n";
        return 2;
    }
    std::filesystem::create_directories(opt.out);
    const std::string md = to_markdown(report);
    std::ofstream(opt.out / "report.md") << md;
    std::ofstream(opt.out / "report.json") << to_json(report).dump(2) << "\n";
    std::cout << "\n"
              << md << "\nfg-soak: report written to " << (opt.out / "report.md").string()
              << " and report.json" << std::endl;
    return report.passed() ? 0 : 1;
}
