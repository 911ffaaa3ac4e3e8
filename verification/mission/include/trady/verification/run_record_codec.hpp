#pragma once
// Campaign records as text, one line per run, every number in full precision: how the ranks of a
// distributed campaign send their shards to the rank that writes the report.

#include <string>
#include <vector>

#include "trady/verification/campaign.hpp"

namespace trady {

/// One line per record, tab-separated, numbers with 17 significant digits (decode_records inverts it
/// exactly).
[[nodiscard]] std::string encode_records(const std::vector<RunRecord>& records);

/// @throws std::invalid_argument naming the line when the text is not what encode_records writes.
[[nodiscard]] std::vector<RunRecord> decode_records(const std::string& text);

}  // namespace trady
