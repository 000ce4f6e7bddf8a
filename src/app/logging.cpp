#include "app/logging.hpp"

#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <memory>

#include "io/journal_stream.hpp"

namespace fg {

namespace {

// syslog(3) priorities, as journald reads them from "<N>" (sd-daemon.h SD_ERR etc.).
int syslog_priority(spdlog::level::level_enum level) {
    switch (level) {
        case spdlog::level::critical:
            return 2;  // LOG_CRIT
        case spdlog::level::err:
            return 3;  // LOG_ERR
        case spdlog::level::warn:
            return 4;  // LOG_WARNING
        case spdlog::level::info:
            return 6;  // LOG_INFO
        default:
            return 7;  // LOG_DEBUG: trace, debug
    }
}

// %* in the pattern: the message's syslog priority digit.
class SyslogPriorityFlag : public spdlog::custom_flag_formatter {
  public:
    void format(const spdlog::details::log_msg& msg, const std::tm&,
                spdlog::memory_buf_t& dest) override {
        dest.push_back(static_cast<char>('0' + syslog_priority(msg.level)));
    }
    std::unique_ptr<custom_flag_formatter> clone() const override {
        return std::make_unique<SyslogPriorityFlag>();
    }
};

}  // namespace

LogTarget detect_log_target() {
    return stderr_is_journal_stream() ? LogTarget::journal : LogTarget::terminal;
}

void setup_logging(const std::string& level, LogTarget target) {
    auto logger = spdlog::stderr_logger_mt("firegimbal");
    if (target == LogTarget::journal) {
        auto formatter = std::make_unique<spdlog::pattern_formatter>();
        formatter->add_flag<SyslogPriorityFlag>('*').set_pattern("<%*>%v");
        logger->set_formatter(std::move(formatter));
    } else {
        logger->set_pattern("%Y-%m-%dT%H:%M:%S.%e %^%l%$ %v");
    }
    logger->set_level(spdlog::level::from_str(level));
    logger->flush_on(spdlog::level::info);
    spdlog::set_default_logger(logger);
}

std::string stderr_error_prefix() {
    return stderr_is_journal_stream() ? "<3>" : "";
}

}  // namespace fg
