// Monte Carlo campaigns (include/mslv/campaign/campaign.hpp).
#include "mslv/campaign/campaign.hpp"

namespace mslv {

CampaignChunk run_campaign(const Mission& mission, const DispersionSampler& sampler, std::uint64_t seed,
                           std::uint64_t first, std::size_t count, const BatchOptions& options) {
  CampaignChunk c;
  c.seed = seed;
  c.first = first;
  c.runs = run_batch(mission, sampler.paths(), sampler.draw(seed, first, count), options);
  return c;
}

CampaignChunk run_campaign(const Mission& mission, std::uint64_t seed, std::uint64_t first, std::size_t count,
                           const BatchOptions& options) {
  return run_campaign(mission, DispersionSampler(mission), seed, first, count, options);
}

}  // namespace mslv
