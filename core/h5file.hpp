// Thin RAII layer over the HDF5 C API: groups, 1D datasets with unit attributes, string attributes.
// A created file is written to <path>.part-<pid> and appears at <path> only by commit(), after a
// successful close; one destroyed without commit() is removed. Every write and every close is
// checked. Debian's serial HDF5 is not thread-safe: an open file holds a process-wide (recursive)
// lock, so threads of a sweep take turns with their short writes.
#pragma once
#include <hdf5.h>

#include <mutex>
#include <string>
#include <vector>

namespace granflux {

class H5File {
 public:
  enum class Mode {
    Create,
    Read,
    Memory
  };  // Memory: a new file held in memory only (h5_image.cpp)
  H5File(const std::string& path, Mode mode);
  // Opens, read-only, the bytes of a file that image() returned (named `name` in messages).
  H5File(const std::vector<unsigned char>& image, const std::string& name);
  ~H5File();
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;

  void commit();  // Create mode: close, check, rename into place (ComputeError on failure)
  void group(const std::string& path);  // creates intermediate groups
  void write(const std::string& path, const std::vector<double>& data,
             const std::string& units = "", const std::string& description = "");
  void attr(const std::string& object, const std::string& name, const std::string& value);
  void attr(const std::string& object, const std::string& name, double value);
  void attr(const std::string& object, const std::string& name, long value);
  // An N-dimensional dataset (row-major data of the given shape), and array attributes (H5MD).
  void write_array(const std::string& path, const std::vector<double>& data,
                   const std::vector<size_t>& shape, const std::string& units = "");
  void write_integers(const std::string& path, const std::vector<long>& data);
  void attr(const std::string& object, const std::string& name, const std::vector<long>& values);
  void attr(const std::string& object, const std::string& name,
            const std::vector<std::string>& values);

  std::vector<double> read(const std::string& path) const;
  // A numeric dataset of any rank, row-major (shape() gives its shape).
  std::vector<double> read_array(const std::string& path) const;
  // The shape of a numeric dataset (InputError naming the path when it is not one).
  std::vector<size_t> shape(const std::string& path) const;
  std::string read_attr_string(const std::string& object, const std::string& name) const;
  double read_attr_double(const std::string& object, const std::string& name) const;
  // A 1D attribute of fixed-width strings (as attr(object, name, vector<string>) writes it).
  std::vector<std::string> read_attr_strings(const std::string& object,
                                             const std::string& name) const;
  bool exists(const std::string& path) const;
  bool has_attr(const std::string& object, const std::string& name) const;
  const std::string& path() const { return path_; }
  // The file's bytes, as they would be on disk (for sending a file between MPI ranks).
  std::vector<unsigned char> image() const;
  // Copies an object (group or dataset, recursively) from another open file.
  void copy_from(const H5File& src, const std::string& from, const std::string& to);

 private:
  std::vector<double> read_numbers(const std::string& path, int max_rank) const;
  void check(herr_t rc, const std::string& what) const;
  static std::recursive_mutex& hdf5_mutex();
  static hid_t create_in_memory(const std::string& name);
  std::unique_lock<std::recursive_mutex> lock_;
  hid_t id_ = -1;
  std::string path_, tmp_;
};

}  // namespace granflux
