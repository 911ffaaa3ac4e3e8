#pragma once
// A Monte Carlo campaign sharded across MPI ranks: rank k runs indices [k·N/K, (k+1)·N/K), the
// shards travel to rank 0 as text (run_record_codec.hpp), and rank 0 merges them into exactly the
// result one process would have produced (each run depends only on the campaign seed and its index).
// Built only when CMake finds MPI (TRADY_HAVE_MPI).

#include <optional>

#include "trady/verification/campaign.hpp"

namespace trady::cli {

/// Whether this binary was built with MPI.
bool mpi_available();

/// Initialises MPI (once), runs this rank's shard with options.jobs threads, gathers on rank 0.
/// Returns the whole campaign on rank 0 and nothing on the other ranks. MPI is finalised at exit.
/// @throws std::runtime_error when the binary has no MPI or an MPI call fails.
std::optional<CampaignResult> run_campaign_mpi(const MissionConfig& base, const CampaignOptions& options);

}  // namespace trady::cli
