// HDF5 layout: /scene (attribute text), /program (version), <group>/profiles/*, <group> attributes.
#include "continuum/result_file.hpp"

#include "continuum/pair_correlation.hpp"
#include "granflux/version.hpp"

namespace granflux {

void write_scene_and_program(H5File& f, const Scene& scene) {
  f.group("/scene");
  f.attr("/scene", "text", scene.echo());
  f.attr("/scene", "path", scene.path);
  f.group("/program");
  f.attr("/program", "name", std::string("granflux"));
  f.attr("/program", "version", std::string(kVersion));
}

void write_solution(H5File& f, const std::string& g, const Scene& scene, const Closure& closure,
                    const SolveReport& rep, const Diagnostics& d) {
  f.group(g);
  f.attr(g, "converged", static_cast<long>(rep.converged));
  f.attr(g, "method", rep.method);
  f.attr(g, "closure", closure.name());
  f.attr(g, "closure_status", closure.status());
  f.attr(g, "closure_terms", closure.describe_terms());
  f.attr(g, "chi", std::string(chi_description(closure.params().chi)));
  f.attr(g, "boundary_family", scene.bc.family);
  f.attr(g, "heat_flux_convention", std::string("q = -kappa dT/dx - mu dn/dx"));
  if (!rep.converged) {
    f.attr(g, "error", rep.error);
    return;
  }
  const std::string p = g + "/profiles";
  const Profiles& pr = rep.profiles;
  f.write(p + "/x", pr.x, "a", "position of disk centres, x in [-(Lx-a)/2, (Lx-a)/2]");
  f.write(p + "/T", pr.T, "m v0^2", "granular temperature (kinetic energy per particle)");
  f.write(p + "/n", pr.n, "a^-2", "number density");
  f.write(p + "/phi", pr.phi, "1", "area fraction pi n a^2/4");
  f.write(p + "/q", pr.q, "m v0^3 / a", "heat flux q_x (q = -kappa dT/dx - mu dn/dx)");
  f.write(p + "/kappa", pr.kappa, "v0 / a", "heat conductivity (kinetic + collisional)");
  f.write(p + "/kappa_kinetic", pr.kappa_kinetic, "v0 / a", "kinetic part of kappa");
  f.write(p + "/kappa_collisional", pr.kappa_collisional, "v0 / a", "collisional part of kappa");
  f.write(p + "/mu", pr.mu, "m v0^3 a", "density-gradient coefficient mu");
  f.write(p + "/zeta", pr.zeta, "m v0^3 / a^3", "energy source per area and time (negative: loss)");
  f.write(p + "/kappa_eff", pr.kappa_eff, "v0 / a", "kappa + mu (dn/dT)_P");
  f.attr(g, "pressure", rep.pressure);
  f.attr(g, "error_estimate", rep.error_estimate.max());
  f.attr(g, "error_estimate_T", rep.error_estimate.T);
  f.attr(g, "error_estimate_n", rep.error_estimate.n);
  f.attr(g, "error_estimate_q", rep.error_estimate.q);
  f.attr(g, "error_estimate_P", rep.error_estimate.P);
  f.attr(g, "newton_iterations", static_cast<long>(rep.newton_iterations));
  f.attr(g, "intervals", static_cast<long>(rep.intervals));
  f.attr(g, "segments", static_cast<long>(rep.segments));
  f.attr(g, "continuation_steps", static_cast<long>(rep.continuation_steps));
  f.attr(g, "solver_seconds", rep.solver_seconds);
  f.attr(g, "T_center", d.T_center);
  f.attr(g, "T_wall_left", d.T_wall_left);
  f.attr(g, "T_wall_right", d.T_wall_right);
  f.attr(g, "n_center", d.n_center);
  f.attr(g, "n_wall_left", d.n_wall_left);
  f.attr(g, "n_wall_right", d.n_wall_right);
  f.attr(g, "T0_mean", d.T0_mean);
  if (d.T0_paper_eq1 > 0) f.attr(g, "T0_paper_eq1", d.T0_paper_eq1);
  if (d.T0_homogeneous > 0) f.attr(g, "T0_homogeneous", d.T0_homogeneous);
  f.attr(g, "integral_zeta", d.integral_zeta);
  f.attr(g, "conservation_residual", d.conservation_residual);
}

}  // namespace granflux
