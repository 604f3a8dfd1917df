// Reproducible dispersion draws (include/mslv/campaign/dispersion.hpp).
#include "mslv/campaign/dispersion.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <set>

#include <Eigen/Cholesky>

#include "mslv/core/constants.hpp"
#include "mslv/core/errors.hpp"
#include "mslv/simulation/mission_parameters.hpp"

namespace mslv {
namespace {

/// SplitMix64's output function: a bijection of 64-bit words with good avalanche.
std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

/// Whether `path` is `pattern` with each "[*]" standing for one "[<digits>]".
bool matches(const std::string& pattern, const std::string& path) {
  std::size_t i = 0, j = 0;
  while (i < pattern.size()) {
    if (pattern.compare(i, 3, "[*]") == 0) {
      if (j >= path.size() || path[j] != '[') return false;
      std::size_t k = j + 1;
      while (k < path.size() && path[k] >= '0' && path[k] <= '9') ++k;
      if (k == j + 1 || k >= path.size() || path[k] != ']') return false;
      i += 3;
      j = k + 1;
    } else {
      if (j >= path.size() || pattern[i] != path[j]) return false;
      ++i;
      ++j;
    }
  }
  return j == path.size();
}

/// Standard normal from two uniforms (Box-Muller, cosine branch).
double standard_normal(std::uint64_t seed, std::uint64_t run, std::uint64_t stream, std::uint64_t attempt) {
  const double u1 = campaign_uniform(seed, run, stream, 2 * attempt);
  const double u2 = campaign_uniform(seed, run, stream, 2 * attempt + 1);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

}  // namespace

double campaign_uniform(std::uint64_t seed, std::uint64_t run, std::uint64_t stream, std::uint64_t counter) {
  const std::uint64_t h = mix64(mix64(mix64(mix64(seed) ^ run) ^ stream) ^ counter);
  return (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53;  // (0, 1): never 0 (log) nor 1
}

DispersionSampler::DispersionSampler(const Mission& nominal) {
  using D = DispersionConfig::Distribution;
  const std::vector<MissionParameter> all = mission_parameters(nominal);
  std::set<std::string> seen;
  for (std::size_t i = 0; i < nominal.dispersions.size(); ++i) {
    const DispersionConfig& d = nominal.dispersions[i];
    const std::string key = "dispersion[" + std::to_string(i + 1) + "]";
    auto fail = [&](const std::string& k, const std::string& msg) -> void {
      throw ConfigError(msg, "", key + "." + k);
    };
    std::vector<std::string> expanded;
    if (d.path.find("[*]") != std::string::npos) {
      for (const auto& p : all)
        if (matches(d.path, p.path)) expanded.push_back(p.path);
      if (expanded.empty()) fail("path", "\"" + d.path + "\" matches no numeric mission field");
    } else {
      try {
        expanded.push_back(find_parameter(nominal, d.path).path);
      } catch (const ConfigError& e) {
        fail("path", "\"" + d.path + "\" is " + e.detail());
      }
    }
    switch (d.distribution) {
      case D::kNormal:
        if (!(std::isfinite(d.sigma) && d.sigma > 0.0)) fail("sigma", "invalid value " + num(d.sigma) + ": must be > 0");
        if (!std::isfinite(d.mean)) fail("mean", "must be a finite number");
        if (!(d.truncation_sigma >= 0.5))  // keeps >= 38 % of the draws; tighter, a uniform is the distribution meant
          fail("truncate_sigma", "invalid value " + num(d.truncation_sigma) + ": must be >= 0.5");
        break;
      case D::kUniform:
        if (!(std::isfinite(d.lower) && std::isfinite(d.upper) && d.lower < d.upper))
          fail("min", "min " + num(d.lower) + " must be below max " + num(d.upper));
        break;
      case D::kChoice:
        if (d.values.empty()) fail("values", "needs at least one value");
        for (double v : d.values)
          if (!std::isfinite(v)) fail("values", "values must be finite numbers");
        if (!d.weights.empty() && d.weights.size() != d.values.size())
          fail("weights", std::to_string(d.weights.size()) + " weights for " + std::to_string(d.values.size()) +
                              " values (give one weight per value, or none for equal chances)");
        for (double w : d.weights)
          if (!(std::isfinite(w) && w >= 0.0)) fail("weights", "invalid weight " + num(w) + ": must be >= 0");
        if (!d.weights.empty() && !(std::accumulate(d.weights.begin(), d.weights.end(), 0.0) > 0.0))
          fail("weights", "the weights sum to zero");
        break;
    }
    for (const auto& p : expanded) {
      if (!seen.insert(p).second) fail("path", "\"" + p + "\" is dispersed twice (one [[dispersion]] per field)");
      Entry e;
      e.config = d;
      e.config.path = p;
      e.stream = entries_.size();
      if (d.distribution == D::kChoice) {
        std::vector<double> w = d.weights.empty() ? std::vector<double>(d.values.size(), 1.0) : d.weights;
        const double total = std::accumulate(w.begin(), w.end(), 0.0);
        double c = 0.0;
        for (double x : w) e.cumulative.push_back(c += x / total);
        // 1 from the last value with a chance on: rounding can never pick a zero-weight tail.
        std::size_t last = w.size() - 1;
        while (last > 0 && w[last] == 0.0) --last;
        for (std::size_t k = last; k < w.size(); ++k) e.cumulative[k] = 1.0;
      }
      entries_.push_back(e);
      paths_.push_back(p);
    }
  }
  nominal_.resize(static_cast<Eigen::Index>(paths_.size()));
  for (std::size_t k = 0; k < paths_.size(); ++k) nominal_(static_cast<Eigen::Index>(k)) = get_parameter(nominal, paths_[k]);

  // Correlations: union the normal entries they connect into groups.
  const std::size_t n = entries_.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  auto root = [&](std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  auto index_of = [&](const std::string& path, const std::string& key) {
    for (std::size_t k = 0; k < n; ++k)
      if (paths_[k] == path) {
        if (entries_[k].config.distribution != D::kNormal)
          throw ConfigError("\"" + path + "\" is not a normal dispersion (only normal dispersions can be correlated)",
                            "", key);
        return k;
      }
    throw ConfigError("\"" + path + "\" has no [[dispersion]] (give it one, normal, before correlating it)", "", key);
  };
  std::vector<std::array<std::size_t, 2>> pairs;
  std::set<std::pair<std::size_t, std::size_t>> pair_seen;
  for (std::size_t c = 0; c < nominal.correlations.size(); ++c) {
    const CorrelationConfig& cc = nominal.correlations[c];
    const std::string key = "correlation[" + std::to_string(c + 1) + "]";
    const std::size_t a = index_of(cc.first, key + ".paths"), b = index_of(cc.second, key + ".paths");
    if (a == b) throw ConfigError("a field cannot be correlated with itself", "", key + ".paths");
    if (!pair_seen.insert({std::min(a, b), std::max(a, b)}).second)
      throw ConfigError("this pair is correlated twice", "", key + ".paths");
    if (!(std::isfinite(cc.coefficient) && cc.coefficient > -1.0 && cc.coefficient < 1.0))
      throw ConfigError("invalid value " + num(cc.coefficient) + ": must be between -1 and 1 (exclusive)", "",
                        key + ".coefficient");
    pairs.push_back({a, b});
    parent[root(a)] = root(b);
  }
  std::vector<long> group_of(n, -1);
  for (std::size_t k = 0; k < n; ++k) {
    if (entries_[k].config.distribution != D::kNormal) continue;
    const std::size_t r = root(k);
    if (group_of[r] < 0) {
      group_of[r] = static_cast<long>(groups_.size());
      groups_.emplace_back();
    }
    Group& g = groups_[static_cast<std::size_t>(group_of[r])];
    g.members.push_back(k);
    g.truncated |= std::isfinite(entries_[k].config.truncation_sigma);
  }
  for (Group& g : groups_) {
    const auto m = static_cast<Eigen::Index>(g.members.size());
    Eigen::MatrixXd c = Eigen::MatrixXd::Identity(m, m);
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      Eigen::Index ia = -1, ib = -1;
      for (Eigen::Index q = 0; q < m; ++q) {
        if (g.members[static_cast<std::size_t>(q)] == pairs[p][0]) ia = q;
        if (g.members[static_cast<std::size_t>(q)] == pairs[p][1]) ib = q;
      }
      if (ia >= 0 && ib >= 0) c(ia, ib) = c(ib, ia) = nominal.correlations[p].coefficient;
    }
    Eigen::LLT<Eigen::MatrixXd> llt(c);
    if (llt.info() != Eigen::Success || llt.matrixL().toDenseMatrix().diagonal().minCoeff() < 1e-9) {
      std::string names;
      for (std::size_t k : g.members) names += (names.empty() ? "" : ", ") + paths_[k];
      throw ConfigError("the correlation coefficients among " + names +
                            " are not consistent (their correlation matrix is not positive definite)",
                        "", "correlation");
    }
    g.cholesky = llt.matrixL();
  }
}

Eigen::VectorXd DispersionSampler::draw(std::uint64_t seed, std::uint64_t run) const {
  using D = DispersionConfig::Distribution;
  using M = DispersionConfig::Mode;
  const auto n = static_cast<Eigen::Index>(entries_.size());
  Eigen::VectorXd x(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Entry& e = entries_[static_cast<std::size_t>(k)];
    const DispersionConfig& d = e.config;
    if (d.distribution == D::kUniform) {
      x(k) = d.lower + (d.upper - d.lower) * campaign_uniform(seed, run, e.stream, 0);
    } else if (d.distribution == D::kChoice) {
      const double u = campaign_uniform(seed, run, e.stream, 0);
      std::size_t c = 0;
      while (c + 1 < e.cumulative.size() && u >= e.cumulative[c]) ++c;
      x(k) = d.values[c];
    }
  }
  constexpr std::uint64_t kMaxAttempts = 100000;
  for (const Group& g : groups_) {
    const auto m = static_cast<Eigen::Index>(g.members.size());
    Eigen::VectorXd z(m), nrm(m);
    for (std::uint64_t attempt = 0;; ++attempt) {
      if (attempt == kMaxAttempts)
        throw ConfigError("no draw of " + paths_[g.members.front()] + " within its truncation in " +
                              std::to_string(kMaxAttempts) + " attempts (truncate_sigma far too small?)",
                          "", "dispersion");
      for (Eigen::Index q = 0; q < m; ++q)
        nrm(q) = standard_normal(seed, run, entries_[g.members[static_cast<std::size_t>(q)]].stream, attempt);
      z.noalias() = g.cholesky.triangularView<Eigen::Lower>() * nrm;
      bool inside = true;
      for (Eigen::Index q = 0; q < m && g.truncated; ++q)
        inside &= std::abs(z(q)) <= entries_[g.members[static_cast<std::size_t>(q)]].config.truncation_sigma;
      if (inside) break;
    }
    for (Eigen::Index q = 0; q < m; ++q) {
      const std::size_t k = g.members[static_cast<std::size_t>(q)];
      x(static_cast<Eigen::Index>(k)) = entries_[k].config.mean + entries_[k].config.sigma * z(q);
    }
  }
  Eigen::VectorXd v(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double v0 = nominal_(k);
    switch (entries_[static_cast<std::size_t>(k)].config.mode) {
      case M::kAdditive: v(k) = v0 + x(k); break;
      case M::kMultiplicative: v(k) = v0 * (1.0 + x(k)); break;
      case M::kAbsolute: v(k) = x(k); break;
    }
  }
  return v;
}

Eigen::MatrixXd DispersionSampler::draw(std::uint64_t seed, std::uint64_t first, std::size_t count) const {
  Eigen::MatrixXd out(static_cast<Eigen::Index>(count), static_cast<Eigen::Index>(entries_.size()));
  for (std::size_t i = 0; i < count; ++i) out.row(static_cast<Eigen::Index>(i)) = draw(seed, first + i).transpose();
  return out;
}

}  // namespace mslv
