// The heat flux over a fixed region (see region_flux.hpp).
#include "coupling/compare/region_flux.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "coupling/compare/transport_fit.hpp"
#include "particles/measurement.hpp"

namespace granflux {

std::vector<int> region_stripes(const StripeGrid& grid, double a, double b) {
  const double half = grid.edge(grid.size());
  if (!(a >= 0 && a < b && b <= half + 1e-9))
    throw InputError(fmt::format("region [{}, {}]: allowed 0 <= a < b <= Lx/2 = {}", a, b, half));
  auto edge_index = [&](double x, const char* which) {
    const double u = (x - grid.edge(0)) / grid.width();
    const long k = std::lround(u);
    if (std::abs(u - static_cast<double>(k)) * grid.width() > 1e-9)
      throw InputError(
          fmt::format("region {} = {} is not a stripe edge (stripe width {}): runs of "
                      "different widths would average over different ranges",
                      which, x, grid.width()));
    return static_cast<int>(k);
  };
  std::vector<int> out;
  for (double s : {-1.0, 1.0}) {
    const int lo = edge_index(s < 0 ? -b : a, s < 0 ? "-b" : "a");
    const int hi = edge_index(s < 0 ? -a : b, s < 0 ? "-a" : "b");
    for (int k = lo; k < hi; ++k) out.push_back(k);
  }
  return out;
}

namespace {
double towards_centre(const std::vector<double>& q, const std::vector<int>& stripes,
                      const StripeGrid& g) {
  double s = 0;
  for (int k : stripes) s += (g.centre(k) < 0 ? 1.0 : -1.0) * q[k];
  return s / static_cast<double>(stripes.size());
}
}  // namespace

RegionFlux region_flux(const RunData& run, double a, double b, int groups) {
  const Observed obs = observed_from(run.profiles);
  if (obs.q.empty())
    throw InputError(fmt::format(
        "{}: the region flux needs the measured q_x (observers q_kin, q_int)", run.path));
  const size_t nb = run.measurement->blocks().blocks();
  if (groups < 4 || static_cast<size_t>(groups) > nb)
    throw InputError(fmt::format("groups = {}: allowed 4 to the run's {} blocks", groups, nb));
  RegionFlux r;
  r.a = a, r.b = b, r.groups = groups;
  const std::vector<int> stripes = region_stripes(obs.grid, a, b);
  r.stripes = static_cast<int>(stripes.size());
  r.value = towards_centre(obs.q, stripes, obs.grid);
  std::vector<double> leave_one_out;
  for (int g = 0; g < groups; ++g)
    leave_one_out.push_back(
        towards_centre(observed_without_group(run, g, groups).q, stripes, obs.grid));
  r.error = jackknife_error(leave_one_out);
  return r;
}

}  // namespace granflux
