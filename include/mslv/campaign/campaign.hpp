#pragma once
/// Monte Carlo campaigns: runs of a mission with its dispersions drawn per run
/// (campaign/dispersion.hpp), flown on worker threads (analysis/batch.hpp). A run is a pure
/// function of (mission, seed, run index), so a campaign can be cut into chunks flown anywhere,
/// in any order, and extended, with the same results (docs/monte-carlo.md).

#include <cstdint>

#include "mslv/analysis/batch.hpp"
#include "mslv/campaign/dispersion.hpp"

namespace mslv {

/// Runs first .. first + count - 1 of a campaign.
struct CampaignChunk {
  std::uint64_t seed = 0;
  std::uint64_t first = 0;  ///< run index of row 0
  /// The flights: parameters = the dispersed paths, values = the drawn field values.
  BatchResult runs;
};

/// Flies runs first .. first + count - 1 of the campaign of `mission` (its dispersions) with
/// `seed`. Throws ConfigError for an invalid dispersion spec; a run that cannot be flown is
/// recorded with its error (see run_batch).
CampaignChunk run_campaign(const Mission& mission, std::uint64_t seed, std::uint64_t first, std::size_t count,
                           const BatchOptions& options = {});
/// The same with a sampler already built from `mission` (checks once for many chunks).
CampaignChunk run_campaign(const Mission& mission, const DispersionSampler& sampler, std::uint64_t seed,
                           std::uint64_t first, std::size_t count, const BatchOptions& options = {});

}  // namespace mslv
