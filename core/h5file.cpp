// HDF5 C API wrapper; every failure becomes an InputError/ComputeError naming the file and object.
#include "core/h5file.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"

namespace granflux {

namespace {
struct Silence {
  Silence() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
const Silence silence_hdf5_stack_printing;
}  // namespace

namespace {
std::recursive_mutex& hdf5_mutex() {
  static std::recursive_mutex m;
  return m;
}
}  // namespace

H5File::H5File(const std::string& path, Mode mode) : lock_(hdf5_mutex()), path_(path) {
  id_ = mode == Mode::Create ? H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT)
                             : H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id_ < 0)
    throw InputError(fmt::format("cannot {} HDF5 file '{}'", mode == Mode::Create ? "create" : "open", path));
}

H5File::~H5File() {
  if (id_ >= 0) H5Fclose(id_);
}

void H5File::copy_from(const H5File& src, const std::string& from, const std::string& to) {
  const size_t slash = to.rfind('/');
  if (slash != std::string::npos && slash > 0) group(to.substr(0, slash));
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  const herr_t rc = H5Ocopy(src.id_, from.c_str(), id_, to.c_str(), H5P_DEFAULT, lcpl);
  H5Pclose(lcpl);
  if (rc < 0) throw ComputeError(fmt::format("HDF5: cannot copy '{}' from '{}' to '{}'", from, src.path_, to));
}

bool H5File::exists(const std::string& path) const {
  // Walk the path so that a missing intermediate group is not an error.
  std::string cur;
  size_t pos = 0;
  while (pos != std::string::npos) {
    size_t next = path.find('/', pos + 1);
    cur = path.substr(0, next);
    if (!cur.empty() && cur != "/" && H5Lexists(id_, cur.c_str(), H5P_DEFAULT) <= 0) return false;
    pos = next;
  }
  return true;
}

void H5File::group(const std::string& path) {
  if (exists(path)) return;
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t g = H5Gcreate2(id_, path.c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT);
  H5Pclose(lcpl);
  if (g < 0) throw ComputeError(fmt::format("HDF5 '{}': cannot create group '{}'", path_, path));
  H5Gclose(g);
}

void H5File::write(const std::string& path, const std::vector<double>& data, const std::string& units,
                   const std::string& description) {
  for (double v : data)
    if (!std::isfinite(v))
      throw ComputeError(fmt::format("refusing to write non-finite value to '{}' in '{}'", path, path_));
  auto slash = path.rfind('/');
  if (slash != std::string::npos && slash > 0) group(path.substr(0, slash));
  hsize_t dims[1] = {data.size()};
  hid_t space = H5Screate_simple(1, dims, nullptr);
  hid_t ds = H5Dcreate2(id_, path.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (ds < 0) {
    H5Sclose(space);
    throw ComputeError(fmt::format("HDF5 '{}': cannot create dataset '{}'", path_, path));
  }
  if (!data.empty()) H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  H5Dclose(ds);
  H5Sclose(space);
  if (!units.empty()) attr(path, "units", units);
  if (!description.empty()) attr(path, "description", description);
}

void H5File::attr(const std::string& object, const std::string& name, const std::string& value) {
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5Tset_cset(type, H5T_CSET_UTF8);
  hid_t space = H5Screate(H5S_SCALAR);
  if (H5Aexists_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT) > 0)
    H5Adelete_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT);
  hid_t a = H5Acreate_by_name(id_, object.c_str(), name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) {
    H5Sclose(space);
    H5Tclose(type);
    throw ComputeError(fmt::format("HDF5 '{}': cannot write attribute '{}' on '{}'", path_, name, object));
  }
  H5Awrite(a, type, value.empty() ? "" : value.data());
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
}

namespace {
void scalar_attr(hid_t file, const std::string& object, const std::string& name, hid_t file_type, hid_t mem_type,
                 const void* value) {
  hid_t space = H5Screate(H5S_SCALAR);
  if (H5Aexists_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT) > 0)
    H5Adelete_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT);
  hid_t a = H5Acreate_by_name(file, object.c_str(), name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT,
                              H5P_DEFAULT);
  H5Awrite(a, mem_type, value);
  H5Aclose(a);
  H5Sclose(space);
}
}  // namespace

void H5File::attr(const std::string& object, const std::string& name, double value) {
  if (!std::isfinite(value))
    throw ComputeError(fmt::format("refusing to write non-finite attribute '{}' on '{}'", name, object));
  scalar_attr(id_, object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void H5File::attr(const std::string& object, const std::string& name, long value) {
  scalar_attr(id_, object, name, H5T_STD_I64LE, H5T_NATIVE_LONG, &value);
}

std::vector<double> H5File::read(const std::string& path) const {
  if (!exists(path)) throw InputError(fmt::format("HDF5 '{}': dataset '{}' not found", path_, path));
  hid_t ds = H5Dopen2(id_, path.c_str(), H5P_DEFAULT);
  hid_t space = H5Dget_space(ds);
  hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<double> out(static_cast<size_t>(n));
  if (n > 0) H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(space);
  H5Dclose(ds);
  return out;
}

std::string H5File::read_attr_string(const std::string& object, const std::string& name) const {
  hid_t a = H5Aopen_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) throw InputError(fmt::format("HDF5 '{}': attribute '{}' of '{}' not found", path_, name, object));
  hid_t type = H5Aget_type(a);
  size_t size = H5Tget_size(type);
  std::string s(size, '\0');
  H5Aread(a, type, s.data());
  H5Tclose(type);
  H5Aclose(a);
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

double H5File::read_attr_double(const std::string& object, const std::string& name) const {
  hid_t a = H5Aopen_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) throw InputError(fmt::format("HDF5 '{}': attribute '{}' of '{}' not found", path_, name, object));
  double v = 0;
  H5Aread(a, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(a);
  return v;
}

}  // namespace granflux
