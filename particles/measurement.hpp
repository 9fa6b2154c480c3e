// The observers a scene asks for, fed by the engine and cut into time blocks (docs/design.md §3).
// Each block holds extensive sums: the flight moments and collisional parts per stripe, the
// velocity histograms, and the engine totals over the block (wall hits, energy and momentum per
// wall, kinetic energy, virial).
#pragma once
#include <memory>
#include <optional>
#include <vector>

#include "core/block_average.hpp"
#include "particles/collisional_transfer.hpp"
#include "particles/flight_moments.hpp"
#include "particles/observer.hpp"
#include "particles/velocity_histogram.hpp"

namespace granflux {

class Engine;

struct MeasurementConfig {
  long N = 0;
  double Lx = 0, Ly = 0;
  bool periodic = false;
  int stripes = 1;
  bool flight = false;       // n, T, u, q_kin, kinetic p_xx
  bool collisional = false;  // q_int, zeta, collisional p_xx
  std::vector<int> histogram_stripes;
  int histogram_bins = 64;
  double histogram_vmax = 0;       // 0: 6 sqrt(T) at the start of the measurement
  double v_left = 0, v_right = 0;  // sawtooth drives, 0 for other walls
};

// Engine totals kept per block, in this order after the observers' sums.
enum GlobalSum {
  kHitsLeft,
  kHitsRight,
  kEnergyLeft,
  kEnergyRight,
  kMomentumLeft,
  kMomentumRight,
  kKineticTime,
  kVxxTime,
  kVirialXX,
  kCollisions,
  kLoss,
  kGlobalSums
};

class Measurement final : public Observer {
 public:
  explicit Measurement(const MeasurementConfig& c);
  // Begins measuring at the engine's present state (attach as observer next); fixes the histogram
  // range.
  void start(const Engine& e);
  // Closes the block since the last call (or start) at the engine's present time.
  void end_block(const Engine& e);

  void flight(double x0, double vx, double vy, double dt) override {
    if (moments_) moments_->flight(x0, vx, vy, dt);
    if (histogram_) histogram_->flight(x0, vx, vy, dt);
  }
  void collision(const CollisionRecord& c) override {
    if (transfer_) transfer_->collision(c);
  }

  const MeasurementConfig& config() const { return cfg_; }
  const StripeGrid& grid() const { return grid_; }
  const BlockSeries& blocks() const { return blocks_; }
  void replace_blocks(BlockSeries b) { blocks_ = std::move(b); }
  // This measurement with other blocks, without copying its own (pooled replicas).
  Measurement with_blocks(BlockSeries b) const;
  double histogram_vmax() const { return histogram_ ? histogram_->v_max() : 0.0; }
  // Offsets of each part in a block's sums (npos when the part is absent).
  static constexpr size_t npos = static_cast<size_t>(-1);
  size_t moments_offset() const { return moments_ ? 0 : npos; }
  size_t transfer_offset() const { return transfer_ ? (moments_ ? moments_->width() : 0) : npos; }
  size_t histogram_offset() const;
  size_t global_offset() const { return width_ - kGlobalSums; }

  std::vector<double> state() const;
  void restore(const std::vector<double>& s);

 private:
  void make_histogram(double v_max);
  MeasurementConfig cfg_;
  StripeGrid grid_;
  std::optional<FlightMoments> moments_;
  std::optional<CollisionalTransfer> transfer_;
  std::optional<VelocityHistogram> histogram_;
  size_t width_ = 0;
  BlockSeries blocks_;
  std::vector<double> totals_at_block_start_;
  std::vector<double> row_;
  double t_start_ = 0, t_block_ = 0;
};

}  // namespace granflux
