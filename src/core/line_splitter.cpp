#include "core/line_splitter.hpp"

#include <stdexcept>

namespace fg {

LineSplitter::LineSplitter(std::size_t max_line) : max_line_(max_line) {
    if (max_line_ == 0) throw std::invalid_argument("LineSplitter max_line is 0, allowed >= 1");
    pending_.reserve(max_line_ + 1);
}

std::vector<std::string> LineSplitter::feed(std::string_view bytes) {
    std::vector<std::string> lines;
    while (!bytes.empty()) {
        const std::size_t nl = bytes.find('\n');
        append(bytes.substr(0, nl));
        if (nl == std::string_view::npos) break;
        finish_line(lines);
        bytes.remove_prefix(nl + 1);
    }
    return lines;
}

// max_line + 1 leaves room for the '\r' of a full-length CRLF line.
void LineSplitter::append(std::string_view chunk) {
    if (discarding_) return;
    if (pending_.size() + chunk.size() > max_line_ + 1) {
        start_discarding();
        return;
    }
    pending_.append(chunk);
}

void LineSplitter::finish_line(std::vector<std::string>& lines) {
    if (discarding_) {
        discarding_ = false;
        return;
    }
    if (!pending_.empty() && pending_.back() == '\r') pending_.pop_back();
    if (pending_.size() > max_line_) {
        ++overlong_dropped_;
    } else if (!pending_.empty()) {
        lines.push_back(pending_);
    }
    pending_.clear();
}

void LineSplitter::start_discarding() {
    ++overlong_dropped_;
    discarding_ = true;
    pending_.clear();
}

}  // namespace fg
