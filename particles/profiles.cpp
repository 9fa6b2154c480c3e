// Derived quantities per block and their blocking analysis (see profiles.hpp).
#include "particles/profiles.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/units.hpp"
#include "particles/measurement.hpp"

namespace granflux {

namespace {

struct Entry {
  std::string name, units, description;
  size_t offset, size;
  bool per_stripe;
};

// Quantities derive() fills, for offsets looked up once (particles/profile_quantities.def).
enum Q {
#define GRANFLUX_PROFILE_QUANTITY(e, name) e,
#include "particles/profile_quantities.def"
#undef GRANFLUX_PROFILE_QUANTITY
  kQuantities
};
const char* const kNames[kQuantities] = {
#define GRANFLUX_PROFILE_QUANTITY(e, name) name,
#include "particles/profile_quantities.def"
#undef GRANFLUX_PROFILE_QUANTITY
};

// The derived vector of one block: a fixed layout of named entries, filled by derive().
class Deriver {
 public:
  Deriver(const Measurement& m, const ProfileOptions& opt) : m_(m), opt_(opt), g_(m.grid()) {
    std::fill(std::begin(o_), std::end(o_), Measurement::npos);
    const MeasurementConfig& c = m.config();
    walls_ = !c.periodic;
    x_lo_ = walls_ ? -(c.Lx - kDiameter) / 2 : -c.Lx / 2;
    x_hi_ = walls_ ? (c.Lx - kDiameter) / 2 : c.Lx / 2;
    for (int k = 0; k < g_.size(); ++k) f_.push_back(g_.accessible_fraction(k, x_lo_, x_hi_));
    const int n = g_.size();
    const bool fl = m.moments_offset() != Measurement::npos,
               co = m.transfer_offset() != Measurement::npos;
    if (fl) {
      add("n", n, "a^-2", "number density of centres per stripe area dx Ly");
      add("T", n, "m v0^2", "granular temperature (T_xx + T_yy)/2, mean velocity removed");
      add("T_xx", n, "m v0^2", "<m v_x^2> - m u_x^2");
      add("T_yy", n, "m v0^2", "<m v_y^2> - m u_y^2");
      add("u_x", n, "v0", "mean velocity");
      add("u_y", n, "v0", "mean velocity");
      add("q_kin", n, "m v0^3 / a", "kinetic heat flux n <m v^2 v_x / 2> (lab frame)");
      add("p_kin", n, "m v0^2 / a^2", "kinetic part of p_xx, n <m v_x^2>");
    }
    if (co) {
      add("q_int", n, "m v0^3 / a", "collisional heat flux, paper Eq. (5), segment distribution");
      add("zeta", n, "m v0^3 / a^3",
          "energy source per area and time, paper Eq. (4) (negative: a loss)");
      add("p_coll", n, "m v0^2 / a^2", "collisional part of p_xx, segment distribution");
      add("zeta_edge", n + 1, "m v0^3 / a^3", "zeta with linear (hat) weights at the stripe edges");
    }
    if (fl && co) {
      add("q_x", n, "m v0^3 / a", "total heat flux q_kin + q_int");
      add("p_xx", n, "m v0^2 / a^2", "normal pressure, kinetic + collisional");
    }
    gadd("T0", "m v0^2", "spatially averaged temperature N^-1 sum m v^2/2 (paper)");
    gadd("pressure", "m v0^2 / a^2", "virial p_xx over the region the centres reach");
    gadd("collision_frequency", "v0 / a",
         "disk-disk collisions per particle and time (2 per collision)");
    gadd("loss_rate", "m v0^3 / a", "energy lost in collisions per length of wall and time");
    if (walls_) {
      for (const char* side : {"left", "right"}) {
        gadd(fmt::format("wall_rate_{}", side), "v0 / a^2", "wall collisions per length and time");
        gadd(fmt::format("wall_power_{}", side), "m v0^3 / a",
             "energy delivered per length and time");
        gadd(fmt::format("wall_force_{}", side), "m v0^2 / a^2", "normal force per length");
      }
    }
    if (fl && co && walls_) {
      outer_ = q_outer_stripes(g_, c.Lx);
      // The stripes are chosen by their centres, so the range moves with the stripe width.
      gadd(
          "q_outer", "m v0^3 / a",
          fmt::format("q_x towards the centre, averaged over the stripes whose centres have |x| >= "
                      "3Lx/8: |x| in [{:.6g}, {:.6g}] at this stripe width",
                      q_outer_from(g_, c.Lx), c.Lx / 2));
    }
    if (opt.histograms && m.histogram_offset() != Measurement::npos) {
      for (int k : c.histogram_stripes) {
        add(fmt::format("pdf_vx/stripe_{}", k), c.histogram_bins, "1 / v0",
            "time-weighted distribution of v_x");
        add(fmt::format("pdf_vy/stripe_{}", k), c.histogram_bins, "1 / v0",
            "time-weighted distribution of v_y");
      }
    }
  }
  size_t size() const { return size_; }
  size_t at(Q q) const { return o_[q]; }
  const std::vector<Entry>& entries() const { return entries_; }
  const std::vector<double>& accessible() const { return f_; }
  size_t at(const std::string& name) const {
    for (const auto& e : entries_)
      if (e.name == name) return e.offset;
    return Measurement::npos;
  }

  void derive(const double* raw, double D, double* out) const {
    const MeasurementConfig& c = m_.config();
    const int n = g_.size();
    const double AD = g_.width() * c.Ly * std::max(D, 1e-300), LD = c.Ly * std::max(D, 1e-300);
    auto put = [&](Q q, int k, double v) { out[o_[q] + k] = v; };
    if (m_.moments_offset() != Measurement::npos) {
      const double* a = raw + m_.moments_offset();
      for (int k = 0; k < n; ++k, a += FlightMoments::kMoments) {
        const double t = a[FlightMoments::kTime];
        const double ux = t > 0 ? a[FlightMoments::kVx] / t : 0,
                     uy = t > 0 ? a[FlightMoments::kVy] / t : 0;
        const double txx = t > 0 ? a[FlightMoments::kVxx] / t - ux * ux : 0;
        const double tyy = t > 0 ? a[FlightMoments::kVyy] / t - uy * uy : 0;
        put(kN, k, t / AD), put(kUx, k, ux), put(kUy, k, uy);
        put(kTxx, k, txx), put(kTyy, k, tyy), put(kT, k, 0.5 * (txx + tyy));
        put(kQkin, k, a[FlightMoments::kEnergyFlux] / AD),
            put(kPkin, k, a[FlightMoments::kVxx] / AD);
      }
    }
    if (m_.transfer_offset() != Measurement::npos) {
      const double* a = raw + m_.transfer_offset();
      for (int k = 0; k < n; ++k, a += CollisionalTransfer::kParts) {
        put(kQint, k, a[CollisionalTransfer::kHeatFlux] / AD);
        put(kZeta, k, a[CollisionalTransfer::kDissipation] / AD);
        put(kPcoll, k, a[CollisionalTransfer::kStress] / AD);
        put(kZetaEdge, k, a[CollisionalTransfer::kEdgeDissipation] / AD);
      }
      put(kZetaEdge, n, *a / AD);  // the last edge follows the per-stripe parts
      if (c.periodic)
        out[o_[kZetaEdge]] = out[o_[kZetaEdge] + n] = out[o_[kZetaEdge]] + out[o_[kZetaEdge] + n];
      if (m_.moments_offset() != Measurement::npos)
        for (int k = 0; k < n; ++k) {
          put(kQx, k, out[o_[kQkin] + k] + out[o_[kQint] + k]);
          put(kPxx, k, out[o_[kPkin] + k] + out[o_[kPcoll] + k]);
        }
    }
    const double* gs = raw + m_.global_offset();
    const double area = walls_ ? (c.Lx - kDiameter) * c.Ly : c.Lx * c.Ly;
    put(kT0, 0, gs[kKineticTime] / (c.N * std::max(D, 1e-300)));
    put(kPressure, 0, (gs[kVxxTime] + gs[kVirialXX]) / (area * std::max(D, 1e-300)));
    put(kFreq, 0, 2.0 * gs[kCollisions] / (c.N * std::max(D, 1e-300)));
    put(kLossRate, 0, gs[kLoss] / LD);
    if (walls_) {
      put(kRateL, 0, gs[kHitsLeft] / LD), put(kRateR, 0, gs[kHitsRight] / LD);
      put(kPowerL, 0, gs[kEnergyLeft] / LD), put(kPowerR, 0, gs[kEnergyRight] / LD);
      put(kForceL, 0, gs[kMomentumLeft] / LD), put(kForceR, 0, gs[kMomentumRight] / LD);
    }
    if (!outer_.empty()) {
      double s = 0;
      for (int k : outer_) s += (g_.centre(k) < 0 ? 1.0 : -1.0) * out[o_[kQx] + k];
      put(kQouter, 0, s / outer_.size());
    }
    if (opt_.histograms && m_.histogram_offset() != Measurement::npos) {
      const double* h = raw + m_.histogram_offset();
      const int bins = c.histogram_bins;
      const double bw = 2.0 * m_.histogram_vmax() / bins;
      for (int k : c.histogram_stripes) {
        for (int comp = 0; comp < 2; ++comp) {
          double total = h[2 * bins + comp];
          for (int b = 0; b < bins; ++b) total += h[comp * bins + b];
          const size_t o = at(fmt::format("{}/stripe_{}", comp == 0 ? "pdf_vx" : "pdf_vy", k));
          for (int b = 0; b < bins; ++b)
            out[o + b] = total > 0 ? h[comp * bins + b] / (total * bw) : 0.0;
        }
        h += 2 * bins + 2;
      }
    }
  }

 private:
  void add(const std::string& name, int n, const char* units, const std::string& description,
           bool per_stripe = true) {
    entries_.push_back({name, units, description, size_, static_cast<size_t>(n), per_stripe});
    for (int q = 0; q < kQuantities; ++q)
      if (name == kNames[q]) o_[q] = size_;
    size_ += n;
  }
  void gadd(const std::string& name, const char* units, const std::string& description) {
    add(name, 1, units, description, false);
  }
  const Measurement& m_;
  ProfileOptions opt_;
  StripeGrid g_;
  bool walls_ = true;
  double x_lo_ = 0, x_hi_ = 0;
  std::vector<double> f_;
  std::vector<int> outer_;
  std::vector<Entry> entries_;
  size_t size_ = 0;
  size_t o_[kQuantities];
};

// Residuals as derived quantities of a block (so their errors carry all correlations).
using ResidualFn = std::function<void(const double* derived, double* out)>;
struct CheckSpec {
  std::string name, description;
  std::vector<double> where;
  ResidualFn f;
  int dof_offset = 0;  // residuals that are not independent (a mean subtracted)
  bool exact = false;
};

}  // namespace

void score_check(BalanceCheck& c, const std::vector<BlockEstimate>& r, int dof_offset) {
  c.residual = r;
  c.dof = std::max(1, static_cast<int>(r.size()) - dof_offset);
  double chi2 = 0;
  for (const auto& e : r) {
    const double z = e.error > 0 ? e.value / e.error : (e.value == 0 ? 0.0 : 1e6);
    c.max_abs_z = std::max(c.max_abs_z, std::min(std::abs(z), 1e6));
    chi2 += std::min(z * z, 1e12);
  }
  c.chi2_per_dof = chi2 / c.dof;
  c.pass = c.max_abs_z < 4.0;
}

const MeasuredValue* MeasuredProfiles::profile(const std::string& name) const {
  for (const auto& p : profiles)
    if (p.name == name) return &p;
  return nullptr;
}
const MeasuredValue* MeasuredProfiles::global(const std::string& name) const {
  for (const auto& p : globals)
    if (p.name == name) return &p;
  return nullptr;
}

MeasuredProfiles analyse_measurement(const Measurement& m, const ProfileOptions& opt) {
  const Deriver d(m, opt);
  const MeasurementConfig& c = m.config();
  const StripeGrid& g = m.grid();
  const int n = g.size();
  const auto& f = d.accessible();
  const bool walls = !c.periodic;

  // The balance checks, as functions of one block's derived vector.
  std::vector<CheckSpec> specs;
  if (d.at(kZeta) != Measurement::npos && walls) {
    specs.push_back({"energy_balance",
                     "sum zeta dx + wall power L + wall power R (q_R - q_L = integral of zeta)",
                     {},
                     [&, w = g.width()](const double* v, double* out) {
                       double s = 0;
                       for (int k = 0; k < n; ++k) s += v[d.at(kZeta) + k] * w;
                       out[0] = s + v[d.at(kPowerL)] + v[d.at(kPowerR)];
                     }});
  }
  if (d.at(kQx) != Measurement::npos) {
    std::vector<int> ks;
    std::vector<double> where;
    for (int k = 0; k + 1 < n; ++k)
      if (f[k] == 1.0 && f[k + 1] == 1.0) ks.push_back(k), where.push_back(g.edge(k + 1));
    if (!ks.empty())
      specs.push_back({"energy_balance_stripes",
                       "(q_x[k+1] - q_x[k])/dx - zeta_edge[k+1] at edges between fully reachable "
                       "stripes (exact "
                       "for stripe averages: zeta_edge is zeta with hat weights of half-width dx)",
                       where, [&, ks, w = g.width()](const double* v, double* out) {
                         for (size_t i = 0; i < ks.size(); ++i) {
                           const int k = ks[i];
                           out[i] = (v[d.at(kQx) + k + 1] - v[d.at(kQx) + k]) / w -
                                    v[d.at(kZetaEdge) + k + 1];
                         }
                       }});
    std::vector<int> reach;
    std::vector<double> rwhere;
    for (int k = 0; k < n; ++k)
      if (f[k] > 0) reach.push_back(k), rwhere.push_back(g.centre(k));
    auto mean_p = [&, reach](const double* v) {
      double s = 0;
      for (int k : reach) s += v[d.at(kPxx) + k] / f[k];
      return s / reach.size();
    };
    specs.push_back({"momentum_flatness",
                     "p_xx[k]/f[k] - mean (f: reachable fraction of the stripe)", rwhere,
                     [&, reach, mean_p](const double* v, double* out) {
                       const double p = mean_p(v);
                       for (size_t i = 0; i < reach.size(); ++i)
                         out[i] = v[d.at(kPxx) + reach[i]] / f[reach[i]] - p;
                     },
                     1});
    if (walls)
      specs.push_back({"momentum_walls",
                       "wall force (left, right) - mean p_xx",
                       {g.edge(0), g.edge(n)},
                       [&, mean_p](const double* v, double* out) {
                         const double p = mean_p(v);
                         out[0] = v[d.at(kForceL)] - p;
                         out[1] = v[d.at(kForceR)] - p;
                       }});
  }
  if (walls) {
    specs.push_back(
        {"wall_identity",
         "wall power - (v_drive/2) wall force, left and right (exact, docs/design.md §2)",
         {g.edge(0), g.edge(n)},
         [&](const double* v, double* out) {
           out[0] = v[d.at(kPowerL)] - 0.5 * c.v_left * v[d.at(kForceL)];
           out[1] = v[d.at(kPowerR)] - 0.5 * c.v_right * v[d.at(kForceR)];
         },
         0,
         true});
  }
  if (walls && opt.symmetric_driving && d.at(kN) != Measurement::npos) {
    std::vector<double> where;
    for (int k = 0; k < n / 2; ++k) where.push_back(g.centre(n - 1 - k));
    for (Q qi : {kN, kT, kQx}) {
      const char* q = kNames[qi];
      const size_t o = d.at(qi);
      if (o == Measurement::npos) continue;
      const double sign = qi == kQx ? 1.0 : -1.0;
      specs.push_back({fmt::format("symmetry_{}", q),
                       std::string(q) == "q_x" ? "q_x(x) + q_x(-x): antisymmetry"
                                               : fmt::format("{0}(x) - {0}(-x)", q),
                       where, [&, o, sign](const double* v, double* out) {
                         for (int k = 0; k < n / 2; ++k)
                           out[k] = v[o + n - 1 - k] + sign * v[o + k];
                       }});
    }
  }
  std::vector<size_t> check_offset;
  size_t total = d.size();
  for (const auto& s : specs)
    check_offset.push_back(total), total += s.where.empty() ? 1 : s.where.size();

  const std::vector<BlockEstimate> est = m.blocks().analyse(
      opt.errors ? BlockSeries::kAnalyse : BlockSeries::kValuesOnly,
      [&](const double* raw, double D, double* out) {
        d.derive(raw, D, out);
        for (size_t i = 0; i < specs.size(); ++i) specs[i].f(out, out + check_offset[i]);
      },
      total);

  MeasuredProfiles r;
  r.grid = g;
  r.accessible = f;
  r.duration = m.blocks().duration();
  r.blocks = m.blocks().blocks();
  r.fine_blocks_per_block = m.blocks().fine_blocks_per_block();
  for (const auto& e : d.entries()) {
    MeasuredValue v{
        e.name, e.units, e.description,
        std::vector<BlockEstimate>(est.begin() + e.offset, est.begin() + e.offset + e.size)};
    for (const auto& x : v.v) r.unconverged += !x.converged;
    if (e.name.rfind("pdf_", 0) == 0)
      r.histograms.push_back(std::move(v));
    else if (!e.per_stripe)
      r.globals.push_back(std::move(v));
    else
      r.profiles.push_back(std::move(v));
  }
  if (!c.histogram_stripes.empty())
    for (int b = 0; b <= c.histogram_bins; ++b)
      r.histogram_edges.push_back(-m.histogram_vmax() +
                                  2.0 * m.histogram_vmax() * b / c.histogram_bins);
  for (size_t i = 0; i < specs.size(); ++i) {
    BalanceCheck ch;
    ch.name = specs[i].name;
    ch.description = specs[i].description;
    ch.where = specs[i].where;
    ch.exact = specs[i].exact;
    const size_t len = specs[i].where.empty() ? 1 : specs[i].where.size();
    score_check(ch,
                std::vector<BlockEstimate>(est.begin() + check_offset[i],
                                           est.begin() + check_offset[i] + len),
                specs[i].dof_offset);
    if (ch.exact) {
      const double scale = std::abs(r.global("wall_power_left")->v[0].value) +
                           std::abs(r.global("wall_power_right")->v[0].value) + 1e-300;
      ch.relative = 0;
      for (const auto& e : ch.residual)
        ch.relative = std::max(ch.relative, std::abs(e.value) / scale);
      ch.pass = ch.relative < 1e-9 || scale < 1e-250;
    }
    r.checks.push_back(std::move(ch));
  }
  return r;
}

std::vector<int> q_outer_stripes(const StripeGrid& g, double Lx) {
  std::vector<int> out;
  for (int k = 0; k < g.size(); ++k)
    if (std::abs(g.centre(k)) >= 3.0 * Lx / 8.0) out.push_back(k);
  if (out.empty()) out = {0, g.size() - 1};
  return out;
}

double q_outer_from(const StripeGrid& g, double Lx) {
  double from = Lx / 2;
  for (int k : q_outer_stripes(g, Lx)) from = std::min(from, std::abs(g.centre(k)) - g.width() / 2);
  return std::max(from, 0.0);
}

std::vector<std::string> target_quantities() { return {"q_outer", "pressure", "temperature"}; }

BlockEstimate target_estimate(const Measurement& m, const std::string& quantity) {
  const Deriver d(m, ProfileOptions{false, false});
  const std::string name = quantity == "temperature" ? "T0" : quantity;
  const size_t o = d.at(name);
  if (o == Measurement::npos)
    throw InputError(fmt::format(
        "measure.target = \"{}\" is not measured by this scene's observers (allowed: {})", quantity,
        fmt::join(target_quantities(), ", ")));
  std::vector<double> buf(d.size());
  return m.blocks().analyse(
      BlockSeries::kAnalyse,
      [&](const double* raw, double D, double* out) {
        d.derive(raw, D, buf.data());
        out[0] = buf[o];
      },
      1)[0];
}

}  // namespace granflux
