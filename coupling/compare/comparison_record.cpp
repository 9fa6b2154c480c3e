// What compare reports: the record of one comparison (its --json and text) and the HDF5 file of
// all.
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/file_header.hpp"
#include "core/units.hpp"
#include "coupling/compare/compare.hpp"

namespace granflux {

ResultRecord Comparison::record() const {
  ResultRecord r;
  r.add("closure", closure, "", "closure");
  r.add("closure_status", closure_status, "", "status");
  r.add("closure_eos", closure_eos, "", "equation of state from");
  r.add("verdict", verdict(), "", "T, n, q in the bulk");
  r.add("p_value", bulk_test.p_value, "1", "T, n, q together: p-value (bulk)");
  r.add("dof", static_cast<long>(bulk_test.dof), "", "T, n, q together: degrees of freedom (bulk)");
  r.add("chi2", bulk_test.chi2, "1", "T, n, q together: calibrated chi2 (bulk)");
  r.add("chi2_raw", bulk_test.chi2_raw, "1",
        "T, n, q together: chi2 with the estimated covariance (bulk)");
  r.add("kappa_resolution", bulk_test.resolution, "1",
        "smallest |kappa_scale - 1| rejected at p = 0.01 with probability 1/2");
  r.add("chi2_dof_all", chi2_dof_all, "1", "T, n, q together: chi2/dof (all)");
  r.add("p_value_all", all.p_value, "1", "T, n, q together: p-value (all)");
  r.add("dof_all", static_cast<long>(all.dof), "", "T, n, q together: degrees of freedom (all)");
  r.add("chi2_dof_bulk", chi2_dof_bulk, "1", "T, n, q together: chi2/dof (bulk)");
  r.add("covariance", bulk_test.covariance(), "", "covariance");
  r.add("shrinkage", bulk_test.shrinkage, "1", "shrinkage of the correlations (bulk)");
  r.add("groups", static_cast<long>(bulk_test.groups), "", "block groups of the covariance");
  r.add("worst_z_bulk", worst_z_bulk, "1", "worst |z| in the bulk");
  r.add("wall_layer_share", wall_layer_share, "1",
        "share of the chi^2 of T, n, q_x outside the bulk");
  r.add("T0_measured", T0_measured, "m v0^2", "T0 measured");
  r.add("T0_measured_error", T0_measured_err, "m v0^2", "T0 measured, error");
  r.add("T0_theory", T0_theory, "m v0^2", "T0 theory");
  r.add("P_measured", P_measured, "m v0^2 / a^2", "P measured");
  r.add("P_measured_error", P_measured_err, "m v0^2 / a^2", "P measured, error");
  r.add("P_theory", P_theory, "m v0^2 / a^2", "P theory");
  r.add("boundary_family", family, "", "boundary family of the theory");
  if (measured_family) {
    r.add("P_theory_error", P_theory_err, "m v0^2 / a^2",
          "P theory, error from the imposed values");
    r.add("measured.x_left", imposed.x_left, "a", "inner interval, left end").h5_name =
        "measured_x_left";
    r.add("measured.x_right", imposed.x_right, "a", "inner interval, right end").h5_name =
        "measured_x_right";
    r.add("measured.T_left", imposed.T_left, "m v0^2", "T imposed at the left end").h5_name =
        "measured_T_left";
    r.add("measured.T_left_error", imposed.T_left_err, "m v0^2", "its error").h5_name =
        "measured_T_left_error";
    r.add("measured.T_right", imposed.T_right, "m v0^2", "T imposed at the right end").h5_name =
        "measured_T_right";
    r.add("measured.T_right_error", imposed.T_right_err, "m v0^2", "its error").h5_name =
        "measured_T_right_error";
    r.add("measured.disks", imposed.disks, "1", "disks between the ends").h5_name =
        "measured_disks";
    r.add("measured.disks_error", imposed.disks_err, "1", "their error").h5_name =
        "measured_disks_error";
  }
  for (const auto& f : fields) {
    const std::string g = fmt::format("fields.{}.", f.name);
    r.add(fmt::format("{}chi2_dof_all", g), f.chi2_dof_all, "1", f.name + ": chi2/dof (all)")
        .in_h5 = false;
    r.add(fmt::format("{}chi2_dof_bulk", g), f.chi2_dof_bulk, "1", f.name + ": chi2/dof (bulk)")
        .in_h5 = false;
    r.add(fmt::format("{}p_value", g), f.bulk_test.p_value, "1", f.name + ": p-value (bulk)")
        .in_h5 = false;
    r.add(fmt::format("{}dof", g), static_cast<long>(f.bulk_test.dof), "", f.name + ": dof (bulk)")
        .in_h5 = false;
    r.add(fmt::format("{}p_value_all", g), f.all.p_value, "1", f.name + ": p-value (all)").in_h5 =
        false;
    r.add(fmt::format("{}dof_all", g), static_cast<long>(f.all.dof), "", f.name + ": dof (all)")
        .in_h5 = false;
    r.add(fmt::format("{}worst_z_bulk", g), f.worst_z_bulk, "1", f.name + ": worst |z| (bulk)")
        .in_h5 = false;
    r.add(fmt::format("{}points_bulk", g), static_cast<long>(f.points_bulk), "",
          f.name + ": points (bulk)")
        .in_h5 = false;
    if (measured_family)
      r.add(fmt::format("{}theory_error_share", g), f.theory_error_share, "1",
            f.name + ": share of the imposed values' errors in the variance")
          .in_h5 = false;
  }
  return r;
}

void Comparison::write(H5File& f) const {
  const std::string g = fmt::format("/compare/{}", closure);
  f.write(fmt::format("{}/x", g), x, "a", "stripe centres");
  f.write(fmt::format("{}/bulk", g), std::vector<double>(bulk.begin(), bulk.end()), "1",
          "1 for stripes in the bulk");
  for (const auto& fc : fields) {
    f.write(g + fmt::format("/{}/measured", fc.name), fc.measured);
    f.write(g + fmt::format("/{}/error", fc.name), fc.error);
    f.write(g + fmt::format("/{}/theory", fc.name), fc.theory, "",
            "continuum solution averaged over the stripe");
    f.write(g + fmt::format("/{}/z", fc.name), fc.z, "1", "(measured - theory) / error");
    if (!fc.theory_error.empty())
      f.write(g + fmt::format("/{}/theory_error", fc.name), fc.theory_error, "",
              "the imposed values' errors propagated into the theory");
    f.attr(g + fmt::format("/{}", fc.name), "chi2_dof_bulk", fc.chi2_dof_bulk);
    f.attr(g + fmt::format("/{}", fc.name), "chi2_dof_all", fc.chi2_dof_all);
    f.attr(g + fmt::format("/{}", fc.name), "p_value", fc.bulk_test.p_value);
    f.attr(g + fmt::format("/{}", fc.name), "dof", static_cast<double>(fc.bulk_test.dof));
  }
  record().write_attributes(f, g);
}

void save_comparisons(const std::string& path, const Scene& scene, const std::string& run_path,
                      double wall_layer, const std::vector<Comparison>& comparisons) {
  H5File f(path, H5File::Mode::Create);
  write_scene_and_program(f, scene);
  for (const auto& c : comparisons) c.write(f);
  f.group("/compare");
  f.attr("/compare", "wall_layer", wall_layer);
  f.attr("/compare", "run", run_path);
  f.commit();
}

}  // namespace granflux
