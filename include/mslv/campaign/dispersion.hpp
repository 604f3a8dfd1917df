#pragma once
/// Reproducible draws of a mission's dispersions ([[dispersion]], [[correlation]]): run i of a
/// campaign with seed s draws the same values on any machine, thread count or backend, and
/// whatever other runs are drawn (docs/monte-carlo.md, "Sampling").

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mslv/simulation/mission.hpp"

namespace mslv {

/// The uniform number in (0, 1) for (seed, run, stream, counter): a counter-based generator
/// (SplitMix64's finaliser chained over the four keys), so any draw of any run can be made
/// without drawing the others. 53 random bits.
double campaign_uniform(std::uint64_t seed, std::uint64_t run, std::uint64_t stream, std::uint64_t counter);

/// Draws mission field values for campaign runs. Built once from a mission's dispersions
/// (checked then: paths, parameters, correlations); draw() is then cheap and thread-safe.
class DispersionSampler {
 public:
  /// Expands `[*]` paths against `nominal`, checks every entry and the correlation matrix.
  /// Throws ConfigError whose key is the entry's ("dispersion[2].sigma", "correlation[1].paths").
  explicit DispersionSampler(const Mission& nominal);

  /// The dispersed key paths (expanded, in file order): the columns of draw().
  const std::vector<std::string>& paths() const { return paths_; }
  /// Nominal values of the paths (in the paths' units).
  const Eigen::VectorXd& nominal() const { return nominal_; }
  /// Field values of run `run` (in the paths' units). Throws ConfigError if a truncated group
  /// found no draw within its bounds in 100 000 attempts (a truncation far too tight).
  Eigen::VectorXd draw(std::uint64_t seed, std::uint64_t run) const;
  /// Rows first .. first + count - 1.
  Eigen::MatrixXd draw(std::uint64_t seed, std::uint64_t first, std::size_t count) const;

 private:
  struct Entry {
    DispersionConfig config;  ///< with the expanded path
    std::size_t stream = 0;   ///< index of its stream of uniforms (its position in paths_)
    std::vector<double> cumulative;  ///< choice: cumulative probabilities (last = 1)
  };
  /// Normal entries that are correlated with each other (connected by [[correlation]]), drawn
  /// together: z = L n with L the Cholesky factor of their correlation matrix.
  struct Group {
    std::vector<std::size_t> members;  ///< indices into entries_
    Eigen::MatrixXd cholesky;          ///< lower triangular
    bool truncated = false;
  };
  std::vector<Entry> entries_;
  std::vector<Group> groups_;
  std::vector<std::string> paths_;
  Eigen::VectorXd nominal_;
};

}  // namespace mslv
