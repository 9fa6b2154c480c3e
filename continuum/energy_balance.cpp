// Right-hand side, wall conditions and scalings of the energy-balance BVP, with exact Jacobians
// from forward-mode automatic differentiation in (ln T, P).
#include "continuum/energy_balance.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "continuum/array_closure.hpp"
#include "continuum/solve_cause.hpp"
#include "core/error.hpp"
#include "core/units.hpp"

namespace granflux {

double reference_temperature(const Scene& scene, const Closure& closure) {
  // (v_L + v_R)/2 * P = -integral zeta dx with n = n0 uniform; every closure here has zeta ~
  // T^{3/2}.
  const double n0 = scene.line_density() / scene.Lx;
  const double vbar =
      0.5 * (scene.bc.eta_left * scene.v_left() + scene.bc.eta_right * scene.v_right());
  const auto* array = dynamic_cast<const ArrayClosure*>(&closure);
  const double Z = array ? array->pressure(n0, 1.0) / n0 : closure.eos().pstar(area_fraction(n0));
  const double z1 = -closure.transport(n0, 1.0).zeta;  // -zeta at T = 1
  if (!(z1 > 0.0) || !(vbar > 0.0)) return 0.0;
  const double sqrtT = vbar * n0 * Z / (z1 * scene.Lx);
  return sqrtT * sqrtT;
}

EnergyBalance::EnergyBalance(const Scene& scene, const Closure& closure)
    : closure_(closure),
      array_(dynamic_cast<const ArrayClosure*>(&closure)),
      x_left_(scene.bc.family == BoundaryFamily::Measured ? scene.bc.x_left : scene.x_left()),
      length_(scene.bc.family == BoundaryFamily::Measured ? scene.bc.x_right - scene.bc.x_left
                                                          : scene.x_right() - scene.x_left()),
      lambda_(scene.bc.family == BoundaryFamily::Measured ? scene.bc.disks / scene.Ly
                                                          : scene.line_density()) {
  if (scene.bc.family == BoundaryFamily::Measured &&
      !(scene.bc.T_left > 0 && scene.bc.T_right > 0 && scene.bc.disks > 0))
    throw InputError(fmt::format(
        "continuum: boundary.family = measured needs boundary.T_left, T_right and disks > 0 "
        "(given: {}, {}, {}); granflux compare RUN takes them from the run",
        scene.bc.T_left, scene.bc.T_right, scene.bc.disks));
  if (scene.left.kind == WallKind::Periodic)
    throw InputError(
        "continuum: walls.left.kind = periodic: the 1D energy balance needs walls on both x sides");
  const BoundaryFamily family = scene.bc.family;
  const bool temp_family = family == BoundaryFamily::Temperature ||
                           family == BoundaryFamily::TemperatureJump ||
                           family == BoundaryFamily::Measured;
  const Wall* walls[2] = {&scene.left, &scene.right};
  const bool efficiency = family == BoundaryFamily::FluxEfficiency;
  const bool knudsen = family == BoundaryFamily::KnudsenLayer;
  const double eta[2] = {efficiency || knudsen ? scene.bc.eta_left : 1.0,
                         efficiency || knudsen ? scene.bc.eta_right : 1.0};
  const double Tw[2] = {scene.bc.T_left, scene.bc.T_right};
  const double jump[2] = {scene.bc.jump_left, scene.bc.jump_right};
  double Tsum = 0.0;
  int nT = 0;
  double input = 0.0;
  for (int k = 0; k < 2; ++k) {
    WallCondition& w = wall_[k];
    if (temp_family) {
      w.kind = family == BoundaryFamily::TemperatureJump ? WallCondition::Jump
                                                         : WallCondition::Temperature;
      w.T_wall = Tw[k];
      w.jump = jump[k];
    } else if (walls[k]->kind == WallKind::Thermal) {
      w.kind = WallCondition::Temperature;
      w.T_wall = walls[k]->temperature;
    } else {
      w.kind = WallCondition::Flux;
      w.v_eta = eta[k] * (walls[k]->kind == WallKind::Sawtooth ? walls[k]->v_drive : 0.0);
      if (knudsen) w.layer = k ? scene.bc.layer_right : scene.bc.layer_left;
      input += w.v_eta;
    }
    if (w.kind != WallCondition::Flux) {
      Tsum += w.T_wall;
      ++nT;
    }
  }
  const bool lossless = closure.dissipationless();
  if (nT == 0) {
    if (input == 0.0 && lossless)
      throw SolveError(SolveCause::NoSteadyState,
                       "no steady state: no wall drives (v_drive = 0) and nothing dissipates; T is "
                       "undetermined");
    if (input == 0.0)
      throw SolveError(
          SolveCause::NoSteadyState,
          "no steady state: no wall drives (v_drive = 0 on both walls); the gas cools to T = 0");
    if (lossless)
      throw SolveError(SolveCause::NoSteadyState,
                       "no steady state: the walls inject energy but zeta = 0 (alpha = 1 or "
                       "closure.zeta = false); T grows without "
                       "bound");
  }
  const double n0 = lambda_ / (family == BoundaryFamily::Measured ? length_ : scene.Lx);
  T_ref_ = nT > 0 ? Tsum / nT : reference_temperature(scene, closure);
  if (!(T_ref_ > 0.0) || !std::isfinite(T_ref_))
    throw ComputeError(fmt::format(
        "no reference temperature: homogeneous estimate T = {} (zeta(n0 = {:.6g}, T = 1) = "
        "{}, must be finite and < 0)",
        T_ref_, n0, closure.transport(n0, 1.0).zeta));
  P_ref_ =
      array_ ? array_->pressure(n0, T_ref_) : n0 * T_ref_ * closure.eos().pstar(area_fraction(n0));
  if (!(P_ref_ > 0.0) || !std::isfinite(P_ref_))
    throw ComputeError(
        fmt::format("no reference pressure: p(n0 = {:.6g}, T = {:.6g}) = {}", n0, T_ref_, P_ref_));
  if (input > 0.0) {
    q_ref_ = 0.5 * input * P_ref_;
  } else {
    const double k = closure.transport(n0, T_ref_).kappa();
    q_ref_ = std::max(k, 1e-300) * T_ref_ / length_;
  }
}

template <class S>
PointStatus EnergyBalance::local(const S& s, const S& Phat, S& T, S& n, Transport<S>& tr,
                                 S& keff) const {
  using std::exp;
  T = exp(s);
  const S P = P_ref_ * Phat;
  if constexpr (std::is_same_v<S, double>) {
    if (array_) {
      const ArrayState st = array_->state(T, P);
      if (!st.ok)
        return st.n >= array_->density_limit() ? PointStatus::DensityDiverges
                                               : PointStatus::NonFinite;
      n = st.n;
      tr = Transport<double>{st.kappa, 0.0, st.mu, st.zeta};
      keff = st.kappa + st.mu * st.dn_dT;
      return PointStatus::Ok;
    }
  }
  bool ok = true;
  n = closure_.eos().density(T, P, &ok);
  if (!ok) return PointStatus::DensityDiverges;
  tr = closure_.transport(n, T);
  keff = tr.kappa() + tr.mu * closure_.eos().dn_dT(n, T);
  return PointStatus::Ok;
}

namespace {
constexpr double kDiffStep = 6.0e-6;  // eps^(1/3): central differences of an ArrayClosure's state
// The state and its four neighbours in (ln T, P_hat) that differenced() reads.
std::array<Vec2, 5> neighbours(const Vec4& y) {
  const double hs = kDiffStep, hp = kDiffStep * std::max(1.0, std::abs(y[3]));
  return {Vec2(y[0], y[3]), Vec2(y[0] + hs, y[3]), Vec2(y[0] - hs, y[3]), Vec2(y[0], y[3] + hp),
          Vec2(y[0], y[3] - hp)};
}
}  // namespace

void EnergyBalance::prefetch(const std::vector<Vec4>& ys, bool jacobian) const {
  if (!array_) return;
  std::vector<double> T, P;
  for (const Vec4& y : ys) {
    const auto pts = neighbours(y);
    for (size_t k = 0; k < (jacobian ? pts.size() : 1); ++k) {
      T.push_back(std::exp(pts[k][0]));
      P.push_back(P_ref_ * pts[k][1]);
    }
  }
  array_->prefetch(T, P);
}

PointStatus EnergyBalance::differenced(const Vec4& y, double& keff, double& zeta, double& n,
                                       Vec2& dkeff, Vec2& dzeta, Vec2& dn) const {
  const auto pts = neighbours(y);
  double K[5], Z[5], N[5];
  for (size_t k = 0; k < pts.size(); ++k) {
    double T;
    Transport<double> tr;
    PointStatus st = local(pts[k][0], pts[k][1], T, N[k], tr, K[k]);
    if (st != PointStatus::Ok) return st;
    Z[k] = tr.zeta;
  }
  const double hs = pts[1][0] - pts[2][0], hp = pts[3][1] - pts[4][1];
  keff = K[0];
  zeta = Z[0];
  n = N[0];
  dkeff = Vec2((K[1] - K[2]) / hs, (K[3] - K[4]) / hp);
  dzeta = Vec2((Z[1] - Z[2]) / hs, (Z[3] - Z[4]) / hp);
  dn = Vec2((N[1] - N[2]) / hs, (N[3] - N[4]) / hp);
  return PointStatus::Ok;
}

PointStatus EnergyBalance::rhs(const Vec4& y, Vec4& f, Mat4* J) const {
  if (array_) {  // the same equations in double, with differenced derivatives
    double keff, zeta, n;
    Vec2 dk, dz, dn;
    PointStatus st;
    if (J) {
      st = differenced(y, keff, zeta, n, dk, dz, dn);
    } else {
      double T;
      Transport<double> tr;
      st = local(y[0], y[3], T, n, tr, keff);
      zeta = tr.zeta;
    }
    if (st != PointStatus::Ok) return st;
    if (!(keff > 0.0)) return PointStatus::KappaEffNonPositive;
    const double T = std::exp(y[0]);
    const double g = -length_ * q_ref_ / (T * keff);
    // d g/d s = -g (1 + (d keff/d s)/keff), d g/d P_hat = -g (d keff/d P_hat)/keff
    const Vec2 dg(-g * (1.0 + dk[0] / keff), -g * dk[1] / keff);
    f << g * y[1], length_ * zeta / q_ref_, length_ * n / lambda_, 0.0;
    if (!f.allFinite()) return PointStatus::NonFinite;
    if (J) {
      J->setZero();
      (*J)(0, 0) = y[1] * dg[0];
      (*J)(0, 1) = g;
      (*J)(0, 3) = y[1] * dg[1];
      (*J)(1, 0) = length_ * dz[0] / q_ref_;
      (*J)(1, 3) = length_ * dz[1] / q_ref_;
      (*J)(2, 0) = length_ * dn[0] / lambda_;
      (*J)(2, 3) = length_ * dn[1] / lambda_;
      if (!J->allFinite()) return PointStatus::NonFinite;
    }
    return PointStatus::Ok;
  }
  AD s(y[0], 2, 0), Ph(y[3], 2, 1), T, n, keff;
  Transport<AD> tr;
  PointStatus st = local(s, Ph, T, n, tr, keff);
  if (st != PointStatus::Ok) return st;
  if (!(keff.value() > 0.0)) return PointStatus::KappaEffNonPositive;
  const AD g = -length_ * q_ref_ / (T * keff);
  const AD fz = length_ * tr.zeta / q_ref_;
  const AD fn = length_ * n / lambda_;
  f << g.value() * y[1], fz.value(), fn.value(), 0.0;
  if (!f.allFinite()) return PointStatus::NonFinite;
  if (J) {
    J->setZero();
    (*J)(0, 0) = y[1] * g.derivatives()[0];
    (*J)(0, 1) = g.value();
    (*J)(0, 3) = y[1] * g.derivatives()[1];
    (*J)(1, 0) = fz.derivatives()[0];
    (*J)(1, 3) = fz.derivatives()[1];
    (*J)(2, 0) = fn.derivatives()[0];
    (*J)(2, 3) = fn.derivatives()[1];
    if (!J->allFinite()) return PointStatus::NonFinite;
  }
  return PointStatus::Ok;
}

PointStatus EnergyBalance::mass_condition(bool right, const Vec4& y, double& g,
                                          Eigen::Matrix<double, 1, 4>& D) const {
  const WallCondition& w = wall_[right ? 1 : 0];
  g = y[2] - (right ? 1.0 : 0.0);
  D = Eigen::Matrix<double, 1, 4>::Zero();
  D(0, 2) = 1.0;
  if (w.layer == 0.0) return PointStatus::Ok;
  // The layer's disks per unit length, c n l_free = c / (2 sqrt2 chi(phi)), enter at the wall: m(0)
  // = +h, m(1) = lambda - h.
  double n;
  Vec2 dn;
  if (array_) {
    double keff, zeta;
    Vec2 dk, dz;
    const PointStatus st = differenced(y, keff, zeta, n, dk, dz, dn);
    if (st != PointStatus::Ok) return st;
  } else {  // only n(T, P) is needed here, not the transport coefficients
    const AD T = exp(AD(y[0], 2, 0)), P = P_ref_ * AD(y[3], 2, 1);
    bool ok = true;
    const AD nad = closure_.eos().density(T, P, &ok);
    if (!ok) return PointStatus::DensityDiverges;
    n = nad.value(), dn = nad.derivatives();
  }
  const AD nd(n, 2, 0);
  const AD h =
      w.layer /
      (2.0 * std::sqrt(2.0) * chi<AD>(closure_.eos().chi_kind(), AD(area_fraction(1.0)) * nd)) /
      lambda_;
  const double sign = right ? 1.0 : -1.0;
  g += sign * h.value();
  D(0, 0) += sign * h.derivatives()[0] * dn[0];
  D(0, 3) += sign * h.derivatives()[0] * dn[1];
  return PointStatus::Ok;
}

PointStatus EnergyBalance::bc(bool right, const Vec4& y, Vec2& g, Mat24* J) const {
  const WallCondition& w = wall_[right ? 1 : 0];
  const double sigma = right ? -1.0 : 1.0;  // inward normal along +x at the left wall
  Mat24 D = Mat24::Zero();
  switch (w.kind) {
    case WallCondition::Flux:
      g[0] = y[1] - sigma * w.v_eta * P_ref_ * y[3] / (2.0 * q_ref_);
      D(0, 1) = 1.0;
      D(0, 3) = -sigma * w.v_eta * P_ref_ / (2.0 * q_ref_);
      break;
    case WallCondition::Temperature:
      g[0] = y[0] - std::log(w.T_wall);
      D(0, 0) = 1.0;
      break;
    case WallCondition::Jump: {
      // T - T_w = l dT/dn_in = -sigma l q / kappa_eff  (Smoluchowski form)
      if (array_) {
        double keff, zeta, n;
        Vec2 dk, dz, dn;
        PointStatus st = differenced(y, keff, zeta, n, dk, dz, dn);
        if (st != PointStatus::Ok) return st;
        if (!(keff > 0.0)) return PointStatus::KappaEffNonPositive;
        const double a = std::exp(y[0]) / w.T_wall, b = sigma * w.jump * q_ref_ / (keff * w.T_wall);
        g[0] = a + b * y[1] - 1.0;
        D(0, 0) = a - b / keff * dk[0] * y[1];
        D(0, 1) = b;
        D(0, 3) = -b / keff * dk[1] * y[1];
        break;
      }
      AD s(y[0], 2, 0), Ph(y[3], 2, 1), T, n, keff;
      Transport<AD> tr;
      PointStatus st = local(s, Ph, T, n, tr, keff);
      if (st != PointStatus::Ok) return st;
      if (!(keff.value() > 0.0)) return PointStatus::KappaEffNonPositive;
      const AD a = T / w.T_wall;
      const AD b = sigma * w.jump * q_ref_ / (keff * w.T_wall);
      g[0] = a.value() + b.value() * y[1] - 1.0;
      D(0, 0) = a.derivatives()[0] + b.derivatives()[0] * y[1];
      D(0, 1) = b.value();
      D(0, 3) = a.derivatives()[1] + b.derivatives()[1] * y[1];
      break;
    }
  }
  Eigen::Matrix<double, 1, 4> Dm;
  const PointStatus mass = mass_condition(right, y, g[1], Dm);
  if (mass != PointStatus::Ok) return mass;
  D.row(1) = Dm;
  if (J) *J = D;
  return g.allFinite() ? PointStatus::Ok : PointStatus::NonFinite;
}

LocalFields EnergyBalance::fields(double xi, const Vec4& y) const {
  double T, n, keff;
  Transport<double> tr;
  LocalFields out{};
  out.x = x_of(xi);
  PointStatus st = local(y[0], y[3], T, n, tr, keff);
  out.T = std::exp(y[0]);
  out.P = P_ref_ * y[3];
  out.q = q_ref_ * y[1];
  if (st != PointStatus::Ok) {
    out.n = out.phi = out.kappa = out.mu = out.zeta = out.kappa_eff = std::nan("");
    return out;
  }
  out.n = n;
  out.phi = area_fraction(n);
  out.kappa_kinetic = tr.kappa_kinetic;
  out.kappa_collisional = tr.kappa_collisional;
  out.kappa = tr.kappa();
  out.mu = tr.mu;
  out.zeta = tr.zeta;
  out.kappa_eff = keff;
  return out;
}

double EnergyBalance::density(const Vec4& y) const {
  if (array_) {
    const ArrayState st = array_->state(std::exp(y[0]), P_ref_ * y[3]);
    return st.ok ? st.n : std::nan("");
  }
  bool ok = true;
  const double n = closure_.eos().density(std::exp(y[0]), P_ref_ * y[3], &ok);
  return ok ? n : std::nan("");
}

std::string EnergyBalance::describe(PointStatus st, double xi, const Vec4& y) const {
  LocalFields f = fields(xi, y);
  const bool finite =
      std::isfinite(f.T) && std::isfinite(f.P) && f.T > 0.0 && f.P > 0.0 &&
      (st == PointStatus::DensityDiverges || (std::isfinite(f.kappa_eff) && std::isfinite(f.mu)));
  if (!finite)
    return fmt::format("the Newton iterate left the admissible range at x = {:.4g} (ln T = {:.4g})",
                       f.x, y[0]);
  switch (st) {
    case PointStatus::KappaEffNonPositive:
      return fmt::format(
          "kappa_eff = kappa + mu (dn/dT)_P = {:.4g} <= 0 at x = {:.4g} (T = {:.4g}, n = {:.4g}, "
          "kappa = {:.4g}, mu = {:.4g}): the heat-flux law is ill-posed there",
          f.kappa_eff, f.x, f.T, f.n, f.kappa, f.mu);
    case PointStatus::DensityDiverges:
      return fmt::format(
          "phi reaches the divergence of chi ({:.4g}) at x = {:.4g} (T = {:.4g}, P = {:.4g})",
          closure_.eos().phi_max(), f.x, f.T, f.P);
    case PointStatus::NonFinite:
      return fmt::format("non-finite value at x = {:.4g} (T = {:.4g}, P = {:.4g})", f.x, f.T, f.P);
    case PointStatus::Ok:
      break;
  }
  return "ok";
}

Vec4 EnergyBalance::scaled(const Vec4& p) const {
  return Vec4(p[0], p[1] / q_ref_, p[2], p[3] / P_ref_);
}
Vec4 EnergyBalance::physical(const Vec4& y) const {
  return Vec4(y[0], y[1] * q_ref_, y[2], y[3] * P_ref_);
}

std::vector<Vec4> EnergyBalance::initial_guess(const std::vector<double>& xi) const {
  std::vector<Vec4> y(xi.size());
  const double qL =
      wall_[0].kind == WallCondition::Flux ? wall_[0].v_eta * P_ref_ / (2 * q_ref_) : 0.0;
  const double qR =
      wall_[1].kind == WallCondition::Flux ? -wall_[1].v_eta * P_ref_ / (2 * q_ref_) : 0.0;
  const double sL =
      wall_[0].kind == WallCondition::Flux ? std::log(T_ref_) : std::log(wall_[0].T_wall);
  const double sR =
      wall_[1].kind == WallCondition::Flux ? std::log(T_ref_) : std::log(wall_[1].T_wall);
  for (size_t i = 0; i < xi.size(); ++i) {
    const double t = xi[i];
    y[i] << sL + t * (sR - sL), qL + t * (qR - qL), t, 1.0;
  }
  return y;
}

std::vector<Vec4> EnergyBalance::from_guess(const Guess& g, const std::vector<double>& xi) const {
  const size_t m = g.xi.size();
  // Slopes from this problem's right-hand side make the interpolant 4th-order accurate on its own
  // solutions; where the right-hand side is inadmissible, centred differences stand in.
  std::vector<Vec4> slope(m), states(m);
  std::vector<Vec4> phys(m);
  for (size_t i = 0; i < m; ++i) phys[i] = Vec4(g.phys[i].data()), states[i] = scaled(phys[i]);
  prefetch(states, false);
  for (size_t i = 0; i < m; ++i) {
    Vec4 f;
    if (rhs(states[i], f, nullptr) == PointStatus::Ok) {
      slope[i] = physical(f);
    } else {
      size_t a = i == 0 ? 0 : i - 1, b = i + 1 == m ? i : i + 1;
      slope[i] = (phys[b] - phys[a]) / (g.xi[b] - g.xi[a]);
    }
  }
  std::vector<Vec4> out(xi.size());
  size_t k = 0;
  for (size_t j = 0; j < xi.size(); ++j) {
    while (k + 2 < m && g.xi[k + 1] < xi[j]) ++k;
    const double h = g.xi[k + 1] - g.xi[k];
    const double t = std::clamp((xi[j] - g.xi[k]) / h, 0.0, 1.0);
    const double h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t);
    const double h01 = t * t * (3 - 2 * t), h11 = t * t * (t - 1);
    Vec4 p = h00 * phys[k] + h10 * h * slope[k] + h01 * phys[k + 1] + h11 * h * slope[k + 1];
    out[j] = scaled(p);
  }
  return out;
}

Guess EnergyBalance::to_guess(const std::vector<double>& xi, const std::vector<Vec4>& y) const {
  Guess g;
  g.xi = xi;
  g.alpha = closure_.alpha();
  for (const auto& v : y) {
    const Vec4 p = physical(v);
    g.phys.push_back({p(0), p(1), p(2), p(3)});
  }
  return g;
}

}  // namespace granflux
