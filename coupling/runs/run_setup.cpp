// Scene -> engine and measurement configuration (see run_setup.hpp).
#include "coupling/runs/run_setup.hpp"

#include <algorithm>
#include <cmath>

#include "continuum/diagnostics.hpp"
#include "core/units.hpp"
#include "particles/engine.hpp"
#include "particles/measurement.hpp"

namespace granflux {

namespace {
WallLaw wall_law(const Wall& w) {
  switch (w.kind) {
    case WallKind::Sawtooth:
      return {WallLawKind::Sawtooth, w.v_drive, 0.0};
    case WallKind::Thermal:
      return {WallLawKind::Thermal, 0.0, w.temperature};
    default:
      return {WallLawKind::Elastic, 0.0, 0.0};
  }
}
}  // namespace

EngineConfig engine_config(const Scene& s, bool check) {
  EngineConfig c;
  c.N = s.N;
  c.Lx = s.Lx;
  c.Ly = s.Ly;
  c.alpha = s.alpha;
  c.periodic_x = s.left.kind == WallKind::Periodic;
  c.left = wall_law(s.left);
  c.right = wall_law(s.right);
  c.seed = s.simulation.seed;
  c.check = check || s.simulation.check;
  const double v = 0.5 * (s.v_left() + s.v_right());
  c.temperature = s.simulation.temperature > 0 ? s.simulation.temperature
                  : (v > 0 && s.alpha < 1)
                      ? paper_eq1_temperature(v, s.alpha, s.line_density(), s.phi0())
                      : 1.0;
  const double n = s.N / (s.Lx * s.Ly);
  const double tau = 1.0 / (2.0 * n * std::sqrt(kPi * c.temperature));  // dilute mean free time
  c.tc = s.simulation.tc >= 0 ? s.simulation.tc : (s.alpha < 1 ? 1e-4 * tau : 0.0);
  return c;
}

bool symmetric_driving(const Scene& s) {
  return s.left.kind == s.right.kind && s.left.kind != WallKind::Periodic &&
         s.v_left() == s.v_right() && s.left.temperature == s.right.temperature;
}

MeasurementConfig measurement_config(const Scene& s) {
  const MeasureSpec& m = s.measure;
  MeasurementConfig c;
  c.N = s.N, c.Lx = s.Lx, c.Ly = s.Ly;
  c.periodic = s.left.kind == WallKind::Periodic;
  c.stripes = static_cast<int>(std::max(1L, std::lround(s.Lx / m.stripe_width)));
  for (const StripeObserverInfo& o : kStripeObservers)
    if (m.wants(o.id))
      c.flight = c.flight || o.flight, c.collisional = c.collisional || o.collisional;
  if (m.wants(StripeObserver::Histograms))
    for (long k : m.histogram_stripes) c.histogram_stripes.push_back(static_cast<int>(k));
  c.histogram_bins = static_cast<int>(m.histogram_bins);
  c.histogram_vmax = m.histogram_vmax;
  c.v_left = s.v_left(), c.v_right = s.v_right();
  return c;
}

}  // namespace granflux
