// Fuzzes the readers of run files: a short measured run is written once; each input is a list of
// damages (an op byte, a target byte, then the op's bytes) applied to a copy of its contents
// (replace a dataset by a group, truncate or extend it, set an element to any double, delete it,
// make the scene text anything or not text), written as a new file and read by load_run (compare,
// fit) and by
// --resume followed by one sample interval, and its time series by the reader Python uses. Errors
// must be InputError/ComputeError; anything else, or a non-finite value in what a reader accepted,
// is a finding.
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/file_header.hpp"
#include "coupling/runs/run_data.hpp"
#include "coupling/runs/run_paths.hpp"
#include "coupling/runs/simulation_file.hpp"
#include "coupling/runs/simulation_run.hpp"
#include "coupling/runs/stripe_samples.hpp"

using namespace granflux;

namespace {

const char* const kScene = R"([system]
N = 64
Lx = 10.0
Ly = 10.0
alpha = 0.9
[simulation]
collisions = 20000
sample_interval = 0.5
[measure]
observers = "all"
warmup = 2.0
)";

struct Model {
  std::map<std::string, std::vector<double>> datasets;
  std::string scene_text;
};

void collect(hid_t file, const std::string& group, Model& m) {
  H5G_info_t info;
  H5Gget_info_by_name(file, group.c_str(), &info, H5P_DEFAULT);
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    char name[256];
    H5Lget_name_by_idx(file, group.c_str(), H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name,
                       H5P_DEFAULT);
    const std::string path = (group == "/" ? "" : group) + "/" + name;
    const hid_t o = H5Oopen(file, path.c_str(), H5P_DEFAULT);
    const H5I_type_t t = H5Iget_type(o);
    H5Oclose(o);
    if (t == H5I_GROUP)
      collect(file, path, m);
    else if (t == H5I_DATASET) {
      const hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT), s = H5Dget_space(d);
      std::vector<double> v(static_cast<size_t>(H5Sget_simple_extent_npoints(s)));
      if (!v.empty()) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
      H5Sclose(s), H5Dclose(d);
      m.datasets[path] = v;
    }
  }
}

const Model& base(std::string& dir) {
  static Model m;
  static std::string d;
  if (d.empty()) {
    char tmpl[] = "/tmp/granflux_fuzz_XXXXXX";
    d = mkdtemp(tmpl);
    SimulationRun run(parse_scene(kScene, "fuzz"));
    run.run();
    run.write(d + "/base.h5", run.result());
    const H5File f(d + "/base.h5", H5File::Mode::Read);
    m.scene_text = f.read_attr_string("/scene", "text");
    const hid_t id = H5Fopen((d + "/base.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    collect(id, "/", m);
    H5Fclose(id);
  }
  dir = d;
  return m;
}

// Writes the damaged model with the raw API (H5File refuses non-finite values, as it should).
void write_raw(const std::string& path, const Model& m, const std::vector<std::string>& groups,
               bool text_as_number) {
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  for (const auto& [p, v] : m.datasets) {
    const hsize_t n = v.size();
    const hid_t s = H5Screate_simple(1, &n, nullptr);
    const hid_t d = H5Dcreate2(f, p.c_str(), H5T_IEEE_F64LE, s, lcpl, H5P_DEFAULT, H5P_DEFAULT);
    if (d >= 0 && n > 0) H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    if (d >= 0) H5Dclose(d);
    H5Sclose(s);
  }
  for (const auto& g : groups) {
    const hid_t h = H5Gcreate2(f, g.c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT);
    if (h >= 0) H5Gclose(h);
  }
  const hid_t g = H5Gcreate2(f, "/scene", lcpl, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t space = H5Screate(H5S_SCALAR);
  if (text_as_number) {
    const double x = 5;
    const hid_t a = H5Acreate2(g, "text", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_DOUBLE, &x), H5Aclose(a);
  } else {
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, std::max<size_t>(1, m.scene_text.size()));
    const hid_t a = H5Acreate2(g, "text", type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, type, m.scene_text.data()), H5Aclose(a), H5Tclose(type);
  }
  H5Sclose(space), H5Gclose(g), H5Pclose(lcpl), H5Fclose(f);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::string dir;
  Model m = base(dir);
  std::vector<std::string> paths;
  for (const auto& [p, v] : m.datasets) paths.push_back(p);
  std::vector<std::string> groups;
  bool text_as_number = false;
  size_t i = 0;
  auto byte = [&]() -> uint8_t { return i < size ? data[i++] : 0; };
  while (i + 2 <= size) {
    const uint8_t op = byte() % 6;
    const std::string& p = paths[byte() % paths.size()];
    std::vector<double>& v = m.datasets[p];
    if (op == 0)
      m.datasets.erase(p), groups.push_back(p);
    else if (op == 1)
      v.resize(v.size() * byte() / 256);
    else if (op == 2 && !v.empty()) {
      const size_t at = (static_cast<size_t>(byte()) << 8 | byte()) % v.size();
      double x = 0;
      uint8_t b[8];
      for (auto& c : b) c = byte();
      std::memcpy(&x, b, 8);
      v[at] = x;
    } else if (op == 3)
      m.datasets.erase(p);
    else if (op == 4)
      v.resize(v.size() + byte(), static_cast<double>(byte()));
    else if (op == 5) {
      const size_t n = byte();
      if (n == 0)
        text_as_number = true;
      else
        m.scene_text.assign(reinterpret_cast<const char*>(data + i), std::min(n, size - i)),
            i += std::min(n, size - i);
    }
  }
  const std::string path = dir + "/damaged.h5";
  write_raw(path, m, groups, text_as_number);
  try {
    // A file that load_run accepts must give finite profiles with non-negative errors: a damaged
    // value let through is a finding like a crash.
    const RunData r = load_run(path);
    const Observed o = observed_from(r.profiles);
    for (size_t f = 0; f < kStripeFields.size(); ++f)
      for (size_t k = 0; k < o.field(f).size(); ++k)
        if (!std::isfinite(o.field(f)[k]) || !(o.field_err(f)[k] >= 0)) __builtin_trap();
  } catch (const InputError&) {
  } catch (const ComputeError&) {
  }
  try {  // the time series, as the Python reader takes it
    const H5File f(path, H5File::Mode::Read);
    const TimeSeries ts = read_series(f, run_paths::kTimeseries);
    for (double t : ts.time)
      if (!std::isfinite(t)) __builtin_trap();
  } catch (const InputError&) {
  }
  try {
    SimulationRun run(parse_scene(kScene, "fuzz"));
    run.resume(path);
    run.step();
    (void)run.result();
  } catch (const InputError&) {
  } catch (const ComputeError&) {
  }
  return 0;
}
