// HDF5 C API wrapper; every failure becomes an InputError/ComputeError naming the file and object.
#include "core/h5file.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.hpp"

namespace granflux {

namespace {
struct Silence {
  // No HDF5 clean-up at exit: every file is closed by its owner, and a file whose close failed on a
  // full disk would make the library's own exit handler crash (HDF5 1.10) after the error was
  // reported.
  Silence() {
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
};
const Silence silence_hdf5_stack_printing;
}  // namespace

std::recursive_mutex& H5File::hdf5_mutex() {
  static std::recursive_mutex m;
  return m;
}

H5File::H5File(const std::string& path, Mode mode) : lock_(hdf5_mutex()), path_(path) {
  if (mode == Mode::Memory) {
    id_ = create_in_memory(path);
    return;
  }
  if (mode == Mode::Create) {
    // Written beside the target, renamed into place by commit(): no file ever looks complete that
    // is not.
    tmp_ = fmt::format("{}.part-{}", path, static_cast<long>(getpid()));
    id_ = H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (id_ < 0)
      throw InputError(
          fmt::format("cannot create HDF5 file '{}' (is its directory writable?)", path));
    return;
  }
  if (!std::filesystem::is_regular_file(path))
    throw InputError(fmt::format("cannot open HDF5 file '{}': no such file", path));
  id_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id_ < 0)
    throw InputError(
        fmt::format("cannot open HDF5 file '{}': not an HDF5 file or unreadable", path));
}

H5File::~H5File() {
  if (id_ >= 0) H5Fclose(id_);
  if (!tmp_.empty()) {
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void H5File::commit() {
  if (tmp_.empty()) return;
  const herr_t flushed = H5Fflush(id_, H5F_SCOPE_GLOBAL);
  const herr_t closed = H5Fclose(id_);
  id_ = -1;
  std::error_code ec;
  if (flushed < 0 || closed < 0) {
    std::filesystem::remove(tmp_, ec);
    tmp_.clear();
    throw ComputeError(fmt::format(
        "cannot write '{}' (disk full or I/O error); nothing was written there", path_));
  }
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) {
    std::filesystem::remove(tmp_, ec);
    tmp_.clear();
    throw ComputeError(fmt::format("cannot move the finished file into '{}'", path_));
  }
  tmp_.clear();
}

void H5File::check(herr_t rc, const std::string& what) const {
  if (rc < 0)
    throw ComputeError(
        fmt::format("HDF5 '{}': cannot write {} (disk full or I/O error)", path_, what));
}

void H5File::copy_from(const H5File& src, const std::string& from, const std::string& to) {
  const size_t slash = to.rfind('/');
  if (slash != std::string::npos && slash > 0) group(to.substr(0, slash));
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  const herr_t rc = H5Ocopy(src.id_, from.c_str(), id_, to.c_str(), H5P_DEFAULT, lcpl);
  H5Pclose(lcpl);
  if (rc < 0)
    throw ComputeError(
        fmt::format("HDF5: cannot copy '{}' from '{}' to '{}'", from, src.path_, to));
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

void H5File::write(const std::string& path, const std::vector<double>& data,
                   const std::string& units, const std::string& description) {
  for (double v : data)
    if (!std::isfinite(v))
      throw ComputeError(
          fmt::format("refusing to write non-finite value to '{}' in '{}'", path, path_));
  auto slash = path.rfind('/');
  if (slash != std::string::npos && slash > 0) group(path.substr(0, slash));
  hsize_t dims[1] = {data.size()};
  hid_t space = H5Screate_simple(1, dims, nullptr);
  hid_t ds =
      H5Dcreate2(id_, path.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (ds < 0) {
    H5Sclose(space);
    throw ComputeError(fmt::format("HDF5 '{}': cannot create dataset '{}'", path_, path));
  }
  const herr_t wrote =
      data.empty() ? 0
                   : H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  const herr_t closed = H5Dclose(ds);
  H5Sclose(space);
  check(std::min(wrote, closed), fmt::format("dataset '{}'", path));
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
  hid_t a = H5Acreate_by_name(id_, object.c_str(), name.c_str(), type, space, H5P_DEFAULT,
                              H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) {
    H5Sclose(space);
    H5Tclose(type);
    throw ComputeError(
        fmt::format("HDF5 '{}': cannot write attribute '{}' on '{}'", path_, name, object));
  }
  const herr_t wrote = H5Awrite(a, type, value.empty() ? "" : value.data());
  const herr_t closed = H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
  check(std::min(wrote, closed), fmt::format("attribute '{}' on '{}'", name, object));
}

namespace {
herr_t scalar_attr(hid_t file, const std::string& object, const std::string& name, hid_t file_type,
                   hid_t mem_type, const void* value) {
  hid_t space = H5Screate(H5S_SCALAR);
  if (H5Aexists_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT) > 0)
    H5Adelete_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT);
  hid_t a = H5Acreate_by_name(file, object.c_str(), name.c_str(), file_type, space, H5P_DEFAULT,
                              H5P_DEFAULT, H5P_DEFAULT);
  H5Sclose(space);
  if (a < 0) return a;
  const herr_t wrote = H5Awrite(a, mem_type, value), closed = H5Aclose(a);
  return std::min(wrote, closed);
}
}  // namespace

void H5File::attr(const std::string& object, const std::string& name, double value) {
  if (!std::isfinite(value))
    throw ComputeError(
        fmt::format("refusing to write non-finite attribute '{}' on '{}'", name, object));
  check(scalar_attr(id_, object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value),
        fmt::format("attribute '{}' on '{}'", name, object));
}

void H5File::attr(const std::string& object, const std::string& name, long value) {
  check(scalar_attr(id_, object, name, H5T_STD_I64LE, H5T_NATIVE_LONG, &value),
        fmt::format("attribute '{}' on '{}'", name, object));
}

std::vector<double> H5File::read(const std::string& path) const { return read_numbers(path, 1); }
std::vector<double> H5File::read_array(const std::string& path) const {
  return read_numbers(path, 32);
}

std::vector<double> H5File::read_numbers(const std::string& path, int max_rank) const {
  if (!exists(path))
    throw InputError(fmt::format("HDF5 '{}': dataset '{}' not found", path_, path));
  const hid_t obj = H5Oopen(id_, path.c_str(), H5P_DEFAULT);
  const bool dataset = obj >= 0 && H5Iget_type(obj) == H5I_DATASET;
  if (obj >= 0) H5Oclose(obj);
  if (!dataset) throw InputError(fmt::format("HDF5 '{}': '{}' is not a dataset", path_, path));
  hid_t ds = H5Dopen2(id_, path.c_str(), H5P_DEFAULT);
  hid_t type = H5Dget_type(ds), space = H5Dget_space(ds);
  const bool numeric = H5Tget_class(type) == H5T_FLOAT || H5Tget_class(type) == H5T_INTEGER;
  const int rank = H5Sget_simple_extent_ndims(space);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  H5Tclose(type);
  herr_t rc = 0;
  std::vector<double> out;
  if (numeric && rank <= max_rank && n >= 0) {
    out.resize(static_cast<size_t>(n));
    if (n > 0) rc = H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  }
  H5Sclose(space);
  H5Dclose(ds);
  if (!numeric || rank > max_rank || n < 0 || rc < 0)
    throw InputError(fmt::format("HDF5 '{}': '{}' is not a readable {}dataset of numbers", path_,
                                 path, max_rank == 1 ? "1D " : ""));
  return out;
}

std::string H5File::read_attr_string(const std::string& object, const std::string& name) const {
  hid_t a = H5Aopen_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0)
    throw InputError(
        fmt::format("HDF5 '{}': attribute '{}' of '{}' not found", path_, name, object));
  hid_t type = H5Aget_type(a);
  const bool fixed_string = H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) == 0;
  const size_t size = fixed_string ? H5Tget_size(type) : 0;
  std::string s(size, '\0');
  const herr_t rc = fixed_string && size > 0 ? H5Aread(a, type, s.data()) : 0;
  H5Tclose(type);
  H5Aclose(a);
  if (!fixed_string || rc < 0)
    throw InputError(
        fmt::format("HDF5 '{}': attribute '{}' of '{}' is not a string", path_, name, object));
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

std::vector<std::string> H5File::read_attr_strings(const std::string& object,
                                                   const std::string& name) const {
  hid_t a = H5Aopen_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0)
    throw InputError(
        fmt::format("HDF5 '{}': attribute '{}' of '{}' not found", path_, name, object));
  hid_t type = H5Aget_type(a), space = H5Aget_space(a);
  const bool fixed = H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) == 0 &&
                     H5Sget_simple_extent_ndims(space) == 1;
  const size_t width = fixed ? H5Tget_size(type) : 0;
  const hssize_t count = fixed ? H5Sget_simple_extent_npoints(space) : 0;
  std::string packed(width * static_cast<size_t>(std::max<hssize_t>(count, 0)), '\0');
  const herr_t rc = fixed && !packed.empty() ? H5Aread(a, type, packed.data()) : 0;
  H5Tclose(type);
  H5Sclose(space);
  H5Aclose(a);
  if (!fixed || rc < 0)
    throw InputError(fmt::format("HDF5 '{}': attribute '{}' of '{}' is not a list of strings",
                                 path_, name, object));
  std::vector<std::string> out;
  for (hssize_t i = 0; i < count; ++i) {
    std::string v = packed.substr(static_cast<size_t>(i) * width, width);
    while (!v.empty() && v.back() == '\0') v.pop_back();
    out.push_back(v);
  }
  return out;
}

double H5File::read_attr_double(const std::string& object, const std::string& name) const {
  hid_t a = H5Aopen_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0)
    throw InputError(
        fmt::format("HDF5 '{}': attribute '{}' of '{}' not found", path_, name, object));
  hid_t type = H5Aget_type(a), space = H5Aget_space(a);
  const bool numeric = (H5Tget_class(type) == H5T_FLOAT || H5Tget_class(type) == H5T_INTEGER) &&
                       H5Sget_simple_extent_npoints(space) == 1;
  H5Tclose(type);
  H5Sclose(space);
  double v = 0;
  const herr_t rc = numeric ? H5Aread(a, H5T_NATIVE_DOUBLE, &v) : -1;
  H5Aclose(a);
  if (rc < 0)
    throw InputError(
        fmt::format("HDF5 '{}': attribute '{}' of '{}' is not a number", path_, name, object));
  return v;
}

void H5File::write_array(const std::string& path, const std::vector<double>& data,
                         const std::vector<size_t>& shape, const std::string& units) {
  size_t count = 1;
  for (size_t d : shape) count *= d;
  if (count != data.size())
    throw ComputeError(fmt::format("HDF5 '{}': {} values do not fill the shape of '{}'", path_,
                                   data.size(), path));
  for (double v : data)
    if (!std::isfinite(v))
      throw ComputeError(
          fmt::format("refusing to write non-finite value to '{}' in '{}'", path, path_));
  const auto slash = path.rfind('/');
  if (slash != std::string::npos && slash > 0) group(path.substr(0, slash));
  const std::vector<hsize_t> dims(shape.begin(), shape.end());
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t ds =
      H5Dcreate2(id_, path.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Sclose(space);
  if (ds < 0) throw ComputeError(fmt::format("HDF5 '{}': cannot create dataset '{}'", path_, path));
  const herr_t wrote =
      data.empty() ? 0
                   : H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  check(std::min(wrote, H5Dclose(ds)), fmt::format("dataset '{}'", path));
  if (!units.empty()) attr(path, "units", units);
}

void H5File::write_integers(const std::string& path, const std::vector<long>& data) {
  const auto slash = path.rfind('/');
  if (slash != std::string::npos && slash > 0) group(path.substr(0, slash));
  const hsize_t n = data.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t ds =
      H5Dcreate2(id_, path.c_str(), H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Sclose(space);
  if (ds < 0) throw ComputeError(fmt::format("HDF5 '{}': cannot create dataset '{}'", path_, path));
  const herr_t wrote =
      data.empty() ? 0 : H5Dwrite(ds, H5T_NATIVE_LONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  check(std::min(wrote, H5Dclose(ds)), fmt::format("dataset '{}'", path));
}

void H5File::attr(const std::string& object, const std::string& name,
                  const std::vector<long>& values) {
  const hsize_t n = values.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t a = H5Acreate_by_name(id_, object.c_str(), name.c_str(), H5T_STD_I64LE, space,
                                    H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Sclose(space);
  if (a < 0)
    throw ComputeError(
        fmt::format("HDF5 '{}': cannot write attribute '{}' on '{}'", path_, name, object));
  const herr_t wrote = H5Awrite(a, H5T_NATIVE_LONG, values.data());
  check(std::min(wrote, H5Aclose(a)), fmt::format("attribute '{}' on '{}'", name, object));
}

void H5File::attr(const std::string& object, const std::string& name,
                  const std::vector<std::string>& values) {
  size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size());
  std::string packed(width * values.size(), '\0');
  for (size_t i = 0; i < values.size(); ++i) packed.replace(i * width, values[i].size(), values[i]);
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, width);
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  const hsize_t n = values.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t a = H5Acreate_by_name(id_, object.c_str(), name.c_str(), type, space, H5P_DEFAULT,
                                    H5P_DEFAULT, H5P_DEFAULT);
  H5Sclose(space);
  if (a < 0) {
    H5Tclose(type);
    throw ComputeError(
        fmt::format("HDF5 '{}': cannot write attribute '{}' on '{}'", path_, name, object));
  }
  const herr_t wrote = H5Awrite(a, type, packed.data());
  H5Tclose(type);
  check(std::min(wrote, H5Aclose(a)), fmt::format("attribute '{}' on '{}'", name, object));
}

std::vector<size_t> H5File::shape(const std::string& path) const {
  if (!exists(path))
    throw InputError(fmt::format("HDF5 '{}': dataset '{}' not found", path_, path));
  const hid_t obj = H5Oopen(id_, path.c_str(), H5P_DEFAULT);
  const bool dataset = obj >= 0 && H5Iget_type(obj) == H5I_DATASET;
  if (obj >= 0) H5Oclose(obj);
  if (!dataset) throw InputError(fmt::format("HDF5 '{}': '{}' is not a dataset", path_, path));
  const hid_t ds = H5Dopen2(id_, path.c_str(), H5P_DEFAULT), type = H5Dget_type(ds),
              space = H5Dget_space(ds);
  const bool numeric = H5Tget_class(type) == H5T_FLOAT || H5Tget_class(type) == H5T_INTEGER;
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Tclose(type), H5Sclose(space), H5Dclose(ds);
  if (!numeric || rank < 0)
    throw InputError(fmt::format("HDF5 '{}': '{}' is not a dataset of numbers", path_, path));
  return std::vector<size_t>(dims.begin(), dims.end());
}

bool H5File::has_attr(const std::string& object, const std::string& name) const {
  return exists(object) && H5Aexists_by_name(id_, object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

}  // namespace granflux
