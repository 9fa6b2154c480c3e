// Profiles, global values and balance checks from the measurement's blocks (docs/design.md §1-§3),
// each with a block-averaged error bar. Stripe area A = dx Ly; per stripe of block duration D:
//   n = t/(A D), u = <v>, T_xx = <v_x^2> - u_x^2, T = (T_xx + T_yy)/2, q_kin = sum t v^2 v_x/2 /(A
//   D), q_int, zeta, p_xx from the segment sums /(A D); q_x = q_kin + q_int, p_xx = kinetic +
//   collisional.
#pragma once
#include <string>
#include <vector>

#include "core/block_average.hpp"
#include "particles/stripe_grid.hpp"

namespace granflux {

class Measurement;

struct MeasuredValue {
  std::string name, units, description;
  std::vector<BlockEstimate> v;  // one per stripe (profiles) or a single entry (globals)
};

// A balance that must hold in a steady state: residuals that should vanish within their error bars.
struct BalanceCheck {
  std::string name, description;
  std::vector<double>
      where;  // x of each residual (stripe centre or interface), or empty for a global one
  std::vector<BlockEstimate> residual;
  int dof = 0;
  double max_abs_z = 0, chi2_per_dof = 0;
  double relative = 0;  // |residual| / scale for exact identities (wall law), else 0
  bool exact = false;   // holds to round-off (tested on the relative residual), not statistically
  bool pass = false;
};

// Scores residuals r (value, error) of a check: z = value/error, dof = |r| - dof_offset (at least
// 1), chi2/dof = sum z^2 / dof, pass when every |z| < 4.
void score_check(BalanceCheck& c, const std::vector<BlockEstimate>& r, int dof_offset);

struct MeasuredProfiles {
  StripeGrid grid;
  std::vector<double> accessible;  // fraction of each stripe disk centres can reach
  double duration = 0;
  size_t blocks = 0, fine_blocks_per_block = 0;
  std::vector<MeasuredValue> profiles, globals, histograms;
  std::vector<double> histogram_edges;
  std::vector<BalanceCheck> checks;
  int unconverged = 0;  // values whose error estimate found no plateau
  const MeasuredValue* profile(const std::string& name) const;
  const MeasuredValue* global(const std::string& name) const;
};

struct ProfileOptions {
  bool symmetric_driving = false;
  bool histograms = true;
  bool errors = true;  // false: values from the totals only (no blocking analysis)
};

MeasuredProfiles analyse_measurement(const Measurement& m, const ProfileOptions& opt);

// Quantities a run can be asked to measure to a relative error: q_outer (q_x averaged, with its
// sign towards the centre, over the outer quarter of each half), pressure, temperature (global T0).
std::vector<std::string> target_quantities();
// The stripes q_outer averages: those whose centres have |x| >= 3Lx/8 (both ends when none do), so
// that its range moves with the stripe width.
std::vector<int> q_outer_stripes(const StripeGrid& g, double Lx);
// Where that range starts: the smallest |x| its stripes reach.
double q_outer_from(const StripeGrid& g, double Lx);
BlockEstimate target_estimate(const Measurement& m, const std::string& quantity);

}  // namespace granflux
