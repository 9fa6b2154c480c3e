// Block bookkeeping of the measurement (see measurement.hpp).
#include "particles/measurement.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "particles/engine.hpp"

namespace granflux {

namespace {
std::vector<double> engine_sums(const Engine& e) {
  const EngineTotals& t = e.totals();
  std::vector<double> g(kGlobalSums);
  g[kHitsLeft] = static_cast<double>(t.wall_hits[0]);
  g[kHitsRight] = static_cast<double>(t.wall_hits[1]);
  g[kEnergyLeft] = t.wall_energy[0];
  g[kEnergyRight] = t.wall_energy[1];
  g[kMomentumLeft] = t.wall_momentum[0];
  g[kMomentumRight] = t.wall_momentum[1];
  g[kKineticTime] = t.kinetic_time_integral;
  g[kVxxTime] = t.vxx_time_integral;
  g[kVirialXX] = t.virial_xx;
  g[kCollisions] = static_cast<double>(t.collisions);
  g[kLoss] = t.collision_loss;
  return g;
}
size_t histogram_width(const MeasurementConfig& c) {
  return c.histogram_stripes.size() * (2 * static_cast<size_t>(c.histogram_bins) + 2);
}
}  // namespace

Measurement::Measurement(const MeasurementConfig& c) : cfg_(c), grid_(c.Lx, c.stripes, c.periodic) {
  if (c.stripes < 1)
    throw InputError(fmt::format("measure: {} stripes; at least one is needed", c.stripes));
  for (int k : c.histogram_stripes)
    if (k < 0 || k >= c.stripes)
      throw InputError(
          fmt::format("measure.histogram_stripes: stripe {} does not exist (allowed: 0 to {})", k,
                      c.stripes - 1));
  if (c.flight) moments_.emplace(grid_);
  if (c.collisional) transfer_.emplace(grid_);
  width_ = (moments_ ? moments_->width() : 0) + (transfer_ ? transfer_->width() : 0) +
           histogram_width(c) + kGlobalSums;
  blocks_ = BlockSeries(width_);
  row_.assign(width_, 0.0);
}

size_t Measurement::histogram_offset() const {
  if (cfg_.histogram_stripes.empty()) return npos;
  return (moments_ ? moments_->width() : 0) + (transfer_ ? transfer_->width() : 0);
}

void Measurement::make_histogram(double v_max) {
  if (cfg_.histogram_stripes.empty()) return;
  if (!(v_max > 0) || !std::isfinite(v_max))
    throw ComputeError(fmt::format("measure: histogram range v_max = {} is not positive", v_max));
  histogram_.emplace(grid_, cfg_.histogram_stripes, cfg_.histogram_bins, v_max);
}

void Measurement::start(const Engine& e) {
  t_start_ = t_block_ = e.time();
  totals_at_block_start_ = engine_sums(e);
  make_histogram(cfg_.histogram_vmax > 0
                     ? cfg_.histogram_vmax
                     : 6.0 * std::sqrt(std::max(e.kinetic_energy() / e.size(), 1e-300)));
}

void Measurement::end_block(const Engine& e) {
  double* out = row_.data();
  if (moments_) moments_->flush(out), out += moments_->width();
  if (transfer_) transfer_->flush(out), out += transfer_->width();
  if (histogram_) histogram_->flush(out), out += histogram_->width();
  const std::vector<double> now = engine_sums(e);
  for (int g = 0; g < kGlobalSums; ++g) out[g] = now[g] - totals_at_block_start_[g];
  totals_at_block_start_ = now;
  blocks_.push(row_.data(), e.time() - t_block_);
  t_block_ = e.time();
}

Measurement Measurement::with_blocks(BlockSeries b) const {
  Measurement m(cfg_);
  m.histogram_ = histogram_;
  m.totals_at_block_start_ = totals_at_block_start_;
  m.t_start_ = t_start_, m.t_block_ = t_block_;
  m.blocks_ = std::move(b);
  return m;
}

// Saved only at block boundaries, where the observers' running sums are empty.
std::vector<double> Measurement::state() const {
  std::vector<double> s = {t_start_, t_block_, histogram_vmax()};
  s.insert(s.end(), totals_at_block_start_.begin(), totals_at_block_start_.end());
  const std::vector<double> b = blocks_.state();
  s.insert(s.end(), b.begin(), b.end());
  return s;
}

void Measurement::restore(const std::vector<double>& s) {
  if (s.size() < 3 + kGlobalSums)
    throw InputError("checkpoint: the measurement state is too short");
  t_start_ = s[0], t_block_ = s[1];
  if (s[2] > 0) make_histogram(s[2]);
  totals_at_block_start_.assign(s.begin() + 3, s.begin() + 3 + kGlobalSums);
  blocks_.restore(std::vector<double>(s.begin() + 3 + kGlobalSums, s.end()));
}

}  // namespace granflux
