// The global numbers of a run's summary (`simulate --json`), listed once with their units, label
// and how replicas pool them: extensive counts add, rates and means over the run are weighted by
// each replica's duration (the pooled totals over the pooled time), the CPU rate by CPU time.
#pragma once
#include "core/block_average.hpp"
#include "core/result_record.hpp"
#include "core/scene.hpp"
#include "coupling/runs/checkpoint.hpp"
#include "particles/profiles.hpp"

namespace granflux {

enum class Pooling { Sum, TimeWeighted, CpuWeighted, Mean, LargestMagnitude, First };

struct SummaryItem {
  const char* name;
  const char* units;
  const char* description;
  Pooling pooling;
};

inline constexpr SummaryItem kRunSummary[] = {
    {"collisions", "", "collisions", Pooling::Sum},
    {"cpu_seconds", "s", "CPU time", Pooling::Sum},
    {"collisions_per_second", "1/s", "collisions per CPU second", Pooling::CpuWeighted},
    {"time", "a / v0", "time", Pooling::Sum},
    {"kinetic_energy_per_particle", "m v0^2", "T now", Pooling::Mean},
    {"mean_kinetic_energy_per_particle", "m v0^2", "T, run mean", Pooling::TimeWeighted},
    {"wall_power_left", "m v0^3 / a^2", "wall power left, per length", Pooling::TimeWeighted},
    {"wall_power_right", "m v0^3 / a^2", "wall power right, per length", Pooling::TimeWeighted},
    {"wall_pressure_left", "m v0^2 / a^2", "wall pressure left", Pooling::TimeWeighted},
    {"wall_pressure_right", "m v0^2 / a^2", "wall pressure right", Pooling::TimeWeighted},
    {"collisional_loss_rate", "m v0^3 / a^2", "collisional loss per length", Pooling::TimeWeighted},
    {"pressure", "m v0^2 / a^2", "pressure (virial)", Pooling::TimeWeighted},
    {"energy_bookkeeping_residual", "1", "energy bookkeeping (relative)",
     Pooling::LargestMagnitude},
    {"tc", "a / v0", "TC model duration", Pooling::First},
    {"tc_elastic_collisions", "", "collisions made elastic by the TC model", Pooling::Sum},
};

// The accuracy target's items (measure.target): its estimate e and whether it stopped the run.
void add_target_items(ResultRecord& s, const MeasureSpec& spec, const BlockEstimate& e,
                      bool reached);
// The measurement's items: its blocks, the warm-up (labelled warmup_label) and each check's pass
// and max|z|.
void add_measurement_items(ResultRecord& s, const MeasuredProfiles& p, const WarmupInfo& w,
                           const std::string& warmup_label);

}  // namespace granflux
