// The summary items a single run and pooled replicas share (see run_summary.hpp).
#include "coupling/runs/run_summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace granflux {

void add_target_items(ResultRecord& s, const MeasureSpec& spec, const BlockEstimate& e,
                      bool reached) {
  const double rel = e.error / std::max(std::abs(e.value), 1e-300);
  s.add("target", std::string(to_string(spec.target)), "", "target");
  s.add("target_rel_error", spec.target_rel_error, "1", "  relative error asked");
  s.add("target_value", e.value, "", "  value");
  s.add("target_error", e.error, "", "  error");
  s.add("reached_rel_error", rel, "1", "  relative error reached");
  s.add("target_reached", reached, "", "  reached");
}

void add_measurement_items(ResultRecord& s, const MeasuredProfiles& p, const WarmupInfo& w,
                           const std::string& warmup_label) {
  s.add("measure_blocks", static_cast<long>(p.blocks), "", "measurement blocks");
  s.add("warmup", std::string(to_string(w.method)), "", "warm-up");
  s.add("warmup_duration", w.duration, "a / v0", warmup_label);
  for (const auto& c : p.checks) {
    s.add(fmt::format("checks.{}.pass", c.name), c.pass).in_text = false;
    s.add(fmt::format("checks.{}.max_abs_z", c.name), c.max_abs_z).in_text = false;
  }
}

}  // namespace granflux
