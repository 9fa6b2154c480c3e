// `granflux snapshot RUN.h5 [--index K|--time T] --png OUT.png | --movie OUT.gif|OUT.mp4`: the
// disks of a run's H5MD snapshots drawn to scale (scripts/plots/plot_snapshot.py, installed in
// share/granflux).
#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/plot_script.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "coupling/runs/snapshot_file.hpp"

namespace granflux::app {

namespace {

struct SnapshotArgs {
  std::string run, png, movie, color = "energy";
  long index = -1;
  double time = -1;
  bool profile = false;
};

int run_snapshot(const SnapshotArgs& a) {
  if (a.png.empty() == a.movie.empty())
    throw InputError("snapshot: give one of --png OUT.png and --movie OUT.gif|OUT.mp4");
  if (!a.movie.empty()) {
    const bool gif = a.movie.ends_with(".gif"), mp4 = a.movie.ends_with(".mp4");
    if (!gif && !mp4)
      throw InputError(fmt::format("--movie {}: the name must end in .gif or .mp4", a.movie));
    if (mp4 && !program_on_path("ffmpeg"))
      throw InputError(fmt::format(
          "--movie {}: an .mp4 needs ffmpeg, which is not installed (give a .gif)", a.movie));
  }
  const SnapshotSeries s = read_snapshots(a.run);
  if (a.index >= static_cast<long>(s.time.size()))
    throw InputError(fmt::format("--index {}: the run holds {} snapshots (allowed: 0 to {})",
                                 a.index, s.time.size(), s.time.size() - 1));
  const size_t frame = a.index >= 0  ? static_cast<size_t>(a.index)
                       : a.time >= 0 ? s.frame_at(a.time)
                                     : 0;
  const std::string out = a.png.empty() ? a.movie : a.png;
  const OutputGuard guard(out, {a.run, s.path}, a.png.empty() ? "--movie" : "--png");
  std::vector<std::string> args = {s.path,
                                   "--frame",
                                   std::to_string(frame),
                                   a.png.empty() ? "--movie" : "--png",
                                   out,
                                   "--color",
                                   a.color,
                                   "--walls",
                                   s.left_wall + "," + s.right_wall};
  if (a.profile) args.push_back("--profile");
  run_plot_script("plot_snapshot.py", args);
  if (a.png.empty())
    fmt::print("{} snapshots of {} disks, t = {:.6g} to {:.6g}\n", s.time.size(), s.disks,
               s.time.front(), s.time.back());
  else
    fmt::print("snapshot {} of {}: t = {:.6g}, {} disks\n", frame, s.time.size(), s.time[frame],
               s.disks);
  fmt::print(stderr, "granflux snapshot: wrote {}\n", out);
  return 0;
}

}  // namespace

std::function<int()> add_snapshot(CLI::App& app) {
  auto args = std::make_shared<SnapshotArgs>();
  auto* cmd =
      app.add_subcommand("snapshot", "Draw the disks of a run's snapshots (a picture or a movie)");
  cmd->add_option("RUN", args->run,
                  "Run file with snapshots (simulation.snapshot_every > 0), or its snapshot file")
      ->required();
  auto* index = cmd->add_option("--index", args->index, "Snapshot number (default 0)")
                    ->check(CLI::NonNegativeNumber);
  cmd->add_option("--time", args->time, "The snapshot nearest to this time")
      ->check(CLI::Range(0.0, 1e300))
      ->excludes(index);
  cmd->add_option("--png", args->png, "Draw one snapshot into this PNG");
  cmd->add_option("--movie", args->movie,
                  "Render all snapshots: .gif (Pillow), or .mp4 (needs ffmpeg)");
  cmd->add_option("--color", args->color, "Colour by kinetic energy or local density")
      ->check(CLI::IsMember({"energy", "density"}));
  cmd->add_flag("--profile", args->profile,
                "With --png: the run's measured density profile in a panel below");
  cmd->footer(
      "Examples:\n  granflux simulate examples/fig2.toml -o run.h5 --set "
      "simulation.snapshot_every=100\n"
      "  granflux snapshot run.h5 --time 2000 --png disks.png\n  granflux snapshot run.h5 --movie "
      "run.gif");
  return [cmd, args]() -> int { return cmd->parsed() ? run_snapshot(*args) : -1; };
}

}  // namespace granflux::app
