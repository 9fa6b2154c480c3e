// `granflux learn RUN... -o CLOSURE.h5`: a closure learnt from runs as corrections to a base
// closure (coupling/learn/learn.hpp), usable as --closure learnt:CLOSURE.h5.
#include <fmt/format.h>

#include <memory>

#include "app/commands.hpp"
#include "app/plot_script.hpp"
#include "core/output_file.hpp"
#include "coupling/workflows.hpp"

namespace granflux::app {

namespace {

struct LearnArgs {
  std::vector<std::string> runs;
  std::string output, png;
  LearnOptions options;
  bool json = false;
};

void print_learn(const LearnResult& r, const std::string& out) {
  const LearntModel& m = r.model;
  fmt::print(
      "closure learnt from {} runs: {} x (1 + correction), Legendre basis in phi on [{:.4f}, "
      "{:.4f}] and alpha on [{:g}, {:g}]\n",
      m.run_paths.size(), m.base, m.phi_lo, m.phi_hi, m.alpha_lo, m.alpha_hi);
  fmt::print("  {:<10} {:>6} {:>7} {:>7} {:>7} {:>9} {:>12}\n", "function", "runs", "deg phi",
             "deg a", "coeffs", "chi2/dof", "held-out/pt");
  for (const LearntReport& rep : r.reports) {
    const CrossValidation& cv = rep.candidates[rep.chosen];
    fmt::print("  {:<10} {:>6} {:>7} {:>7} {:>7} {:>9.3g} {:>12.3g}\n", rep.name, rep.runs,
               cv.basis.degree_phi, cv.basis.degree_alpha, rep.parameters, rep.chi2_dof(),
               cv.chi2 / cv.points);
    if (!rep.why.empty()) fmt::print("    note: {}\n", rep.why);
  }
  fmt::print("  mu: {}\n", m.mu_from);
  for (const std::string& s : r.skipped) fmt::print("  not learnt from: {}\n", s);
  fmt::print(
      "  (chi2 with each run's jackknife covariance; held-out: each run predicted by the fit to "
      "the others; {} s)\n",
      fmt::format("{:.2f}", r.seconds));
  fmt::print("  use it: granflux compare RUN --closure learnt:{}\n", out);
}

int run_learn(const LearnArgs& a) {
  std::unique_ptr<OutputGuard> png_guard;
  std::vector<std::string> inputs = a.runs;
  inputs.push_back(a.output);
  if (!a.png.empty()) png_guard = std::make_unique<OutputGuard>(a.png, inputs, "--png");
  const LearnResult r = learn_to_file(a.runs, a.output, a.options);
  if (a.json)
    print_record(r.record(), true);
  else
    print_learn(r, a.output);
  fmt::print(stderr, "granflux learn: wrote {}\n", a.output);
  if (!a.png.empty()) {
    run_plot_script("plot_learn.py", {a.output, a.png});
    fmt::print(stderr, "granflux learn: wrote {}\n", a.png);
  }
  return 0;
}

}  // namespace

std::function<int()> add_learn(CLI::App& app) {
  auto args = std::make_shared<LearnArgs>();
  auto* cmd = app.add_subcommand(
      "learn",
      "Learn a closure from runs: corrections to a base closure, chosen by cross-validation");
  cmd->add_option("RUN", args->runs,
                  "Result files of `granflux simulate` (observers paper and p_xx), two or more")
      ->required();
  cmd->add_option("-o,--output", args->output, "HDF5 file of the learnt closure")->required();
  cmd->add_option("--base", args->options.base, "Closure the corrections multiply")
      ->capture_default_str();
  cmd->add_option("--mu", args->options.mu,
                  "auto (cross-validation decides), learnt, or base (mu kept at the base's)")
      ->capture_default_str();
  cmd->add_option("--wall-layer", args->options.wall_layer,
                  "Diameters next to each wall not learnt from")
      ->capture_default_str();
  cmd->add_option("--max-anisotropy", args->options.max_anisotropy,
                  "Stripes with |T_xx/T_yy - 1| above this are not learnt from")
      ->capture_default_str();
  cmd->add_option("--groups", args->options.groups,
                  "Jackknife groups of blocks (default: automatic)");
  cmd->add_option("--max-degree-phi", args->options.max_degree_phi, "Largest degree in phi tried")
      ->capture_default_str();
  cmd->add_option("--max-degree-alpha", args->options.max_degree_alpha,
                  "Largest degree in alpha tried")
      ->capture_default_str();
  cmd->add_option("--prior-width", args->options.prior_width,
                  "Width of each coefficient's Gaussian prior")
      ->capture_default_str();
  cmd->add_option("--png", args->png,
                  "Also plot p*, zeta*, kappa*, mu* against phi beside the published closures");
  cmd->add_flag("--json", args->json, "Print the summary as JSON on stdout");
  cmd->footer(
      "Examples:\n  granflux learn a099.h5 a09.h5 a08.h5 -o learnt.h5 --png learnt.png\n"
      "  granflux closures --against held_out.h5 --closure learnt:learnt.h5");
  return [cmd, args]() -> int { return cmd->parsed() ? run_learn(*args) : -1; };
}

}  // namespace granflux::app
