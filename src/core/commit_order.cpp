#include "core/commit_order.hpp"

#include <stdexcept>

namespace fg {

CommitOrder::Ticket CommitOrder::take(const std::string& camera) {
    return cameras_[camera].next_taken++;
}

bool CommitOrder::is_turn(const std::string& camera, Ticket ticket) const {
    const auto it = cameras_.find(camera);
    return it != cameras_.end() && it->second.turn == ticket;
}

void CommitOrder::done(const std::string& camera, Ticket ticket) {
    if (!is_turn(camera, ticket)) {
        throw std::logic_error("commit order: ticket " + std::to_string(ticket) + " of camera " +
                               camera + " is done out of its turn");
    }
    ++cameras_[camera].turn;
}

}  // namespace fg
