#pragma once
// The modular-mode side information we send: a fixed MA tree (one leaf per channel, all
// with the clamped-gradient predictor) and the GroupHeader of each modular stream.

#include "fastjxl/bit_writer.hpp"

namespace fg::fastjxl {

/// The tree's leaf (= context) that codes channel `c` of an image with `channels` channels.
unsigned context_of_channel(unsigned c, unsigned channels);

/// The MA tree with its own histograms, as DecodeTree reads it (global tree).
void write_ma_tree(BitWriter& out, unsigned channels);

/// GroupHeader: use the global tree, default weighted-predictor header, and for the global
/// stream of an RGB image the YCoCg reversible colour transform over channels 0..2.
void write_group_header(BitWriter& out, bool with_rct);

}  // namespace fg::fastjxl
