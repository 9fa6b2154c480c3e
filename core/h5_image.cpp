// H5File in memory (HDF5's core driver without a backing store): a file built in memory, its bytes,
// and a file opened from such bytes. A replica's part of a run file travels between MPI ranks this
// way, so that every rank writes it with the same code as a file on disk.
#include <fmt/format.h>

#include "core/error.hpp"
#include "core/h5file.hpp"

namespace granflux {

namespace {
constexpr size_t kIncrement = 1 << 20;  // the core driver grows its buffer by this much
}

hid_t H5File::create_in_memory(const std::string& name) {
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_core(fapl, kIncrement, 0);
  const hid_t id = H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (id < 0) throw ComputeError(fmt::format("cannot create the in-memory HDF5 file '{}'", name));
  return id;
}

H5File::H5File(const std::vector<unsigned char>& image, const std::string& name)
    : lock_(hdf5_mutex()), path_(name) {
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_core(fapl, kIncrement, 0);
  H5Pset_file_image(fapl, const_cast<unsigned char*>(image.data()), image.size());
  id_ = image.empty() ? -1 : H5Fopen(name.c_str(), H5F_ACC_RDONLY, fapl);
  H5Pclose(fapl);
  if (id_ < 0)
    throw InputError(fmt::format("'{}': {} bytes that are not an HDF5 file", name, image.size()));
}

std::vector<unsigned char> H5File::image() const {
  check(H5Fflush(id_, H5F_SCOPE_GLOBAL), "the in-memory file");
  const ssize_t n = H5Fget_file_image(id_, nullptr, 0);
  if (n < 0) throw ComputeError(fmt::format("HDF5 '{}': cannot take the file's image", path_));
  std::vector<unsigned char> bytes(static_cast<size_t>(n));
  if (H5Fget_file_image(id_, bytes.data(), bytes.size()) != n)
    throw ComputeError(fmt::format("HDF5 '{}': cannot take the file's image", path_));
  return bytes;
}

}  // namespace granflux
