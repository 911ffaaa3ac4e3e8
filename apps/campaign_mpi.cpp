#include "campaign_mpi.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "trady/verification/run_record_codec.hpp"

#ifdef TRADY_HAVE_MPI
#include <mpi.h>
#endif

namespace trady::cli {

#ifdef TRADY_HAVE_MPI
namespace {

void check(int code, const char* call) {
  if (code != MPI_SUCCESS)
    throw std::runtime_error(std::string("MPI: ") + call + " failed with code " + std::to_string(code));
}

void initialise_once() {
  int initialised = 0;
  check(MPI_Initialized(&initialised), "MPI_Initialized");
  if (initialised) return;
  check(MPI_Init(nullptr, nullptr), "MPI_Init");
  std::atexit([] {
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (!finalised) MPI_Finalize();
  });
}

}  // namespace

bool mpi_available() { return true; }

std::optional<CampaignResult> run_campaign_mpi(const MissionConfig& base, const CampaignOptions& options) {
  initialise_once();
  int rank = 0;
  int size = 1;
  check(MPI_Comm_rank(MPI_COMM_WORLD, &rank), "MPI_Comm_rank");
  check(MPI_Comm_size(MPI_COMM_WORLD, &size), "MPI_Comm_size");
  const long first = options.runs * rank / size;
  const long last = options.runs * (rank + 1) / size;
  CampaignOptions mine = options;
  if (rank != 0) mine.progress = nullptr;
  CampaignResult shard = run_campaign_shard(base, mine, first, last - first);

  const std::string text = encode_records(shard.records);
  const int length = static_cast<int>(text.size());
  std::vector<int> lengths(static_cast<std::size_t>(size), 0);
  check(MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Gather");
  std::vector<int> offsets(static_cast<std::size_t>(size), 0);
  int total = 0;
  for (int k = 0; k < size; ++k) {
    offsets[static_cast<std::size_t>(k)] = total;
    total += lengths[static_cast<std::size_t>(k)];
  }
  std::string all(rank == 0 ? static_cast<std::size_t>(total) : 0, '\0');
  check(MPI_Gatherv(text.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0,
                    MPI_COMM_WORLD),
        "MPI_Gatherv");
  double wall = shard.wall_time_s;
  double longest = 0.0;
  check(MPI_Reduce(&wall, &longest, 1, MPI_DOUBLE, MPI_MAX, 0, MPI_COMM_WORLD), "MPI_Reduce");
  if (rank != 0) return std::nullopt;

  CampaignResult merged = shard;
  merged.first = 0;
  merged.records = decode_records(all);
  merged.jobs = options.jobs * size;
  merged.wall_time_s = longest;
  return merged;
}

#else

bool mpi_available() { return false; }

std::optional<CampaignResult> run_campaign_mpi(const MissionConfig&, const CampaignOptions&) {
  throw std::runtime_error("this trady was built without MPI (install libopenmpi-dev and rebuild)");
}

#endif

}  // namespace trady::cli
