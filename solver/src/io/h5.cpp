#include "h5.h"

#include <stdexcept>

namespace ballast::dem::h5 {
namespace {

// HDF5 would print its own error stack on every failure; we report failures ourselves.
struct Quiet {
  Quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
} const quiet;

struct Id {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Id() {
    if (id >= 0) close(id);
  }
};

}  // namespace

File File::create(const std::filesystem::path& path) {
  // The 1.8 file format stores attributes over 64 KiB (a checkpoint's servo and load history can
  // outgrow that) densely; the default earliest format refuses them. h5py reads both.
  Id access{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
  H5Pset_libver_bounds(access.id, H5F_LIBVER_V18, H5F_LIBVER_LATEST);
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.id);
  if (id < 0) throw std::runtime_error(path.string() + ": cannot create HDF5 file");
  return File(id, path);
}

File File::open(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error(path.string() + ": no such file");
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) throw std::runtime_error(path.string() + ": not an HDF5 file (or truncated)");
  return File(id, path);
}

File::File(File&& other) noexcept : id_(other.id_), path_(std::move(other.path_)) { other.id_ = -1; }

File::~File() {
  if (id_ >= 0) H5Fclose(id_);
}

void File::fail(const std::string& what) const { throw std::runtime_error(path_.string() + ": " + what); }

void File::write_raw(const std::string& name, hid_t type, const void* data, std::size_t rows, std::size_t cols) {
  const hsize_t dims[2] = {rows, cols};
  Id space{H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr), H5Sclose};
  Id links{H5Pcreate(H5P_LINK_CREATE), H5Pclose};
  H5Pset_create_intermediate_group(links.id, 1);
  Id set{H5Dcreate2(id_, name.c_str(), type, space.id, links.id, H5P_DEFAULT, H5P_DEFAULT), H5Dclose};
  if (set.id < 0 || (rows > 0 && H5Dwrite(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0))
    fail("cannot write dataset '" + name + "'");
}

void File::write(const std::string& name, const double* data, std::size_t rows, std::size_t cols) {
  write_raw(name, H5T_NATIVE_DOUBLE, data, rows, cols);
}
void File::write(const std::string& name, const std::uint32_t* data, std::size_t rows) {
  write_raw(name, H5T_NATIVE_UINT32, data, rows, 1);
}
void File::write(const std::string& name, const std::uint8_t* data, std::size_t rows) {
  write_raw(name, H5T_NATIVE_UINT8, data, rows, 1);
}

void File::write_text(const std::string& attribute, const std::string& text) {
  Id type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, text.size() + 1);
  Id space{H5Screate(H5S_SCALAR), H5Sclose};
  Id attr{H5Acreate2(id_, attribute.c_str(), type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (attr.id < 0 || H5Awrite(attr.id, type.id, text.c_str()) < 0)
    fail("cannot write attribute '" + attribute + "'");
}

void File::read_raw(const std::string& name, hid_t type, void* data, std::size_t& rows, std::size_t cols,
                    bool size_only) const {
  if (H5Lexists(id_, name.c_str(), H5P_DEFAULT) <= 0) fail("missing dataset '" + name + "'");
  Id set{H5Dopen2(id_, name.c_str(), H5P_DEFAULT), H5Dclose};
  Id space{H5Dget_space(set.id), H5Sclose};
  if (set.id < 0 || space.id < 0) fail("cannot open dataset '" + name + "'");
  hsize_t dims[2] = {0, 1};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  if (rank != (cols == 1 ? 1 : 2) || H5Sget_simple_extent_dims(space.id, dims, nullptr) < 0 ||
      (cols != 1 && dims[1] != cols) || (rows != any_rows && dims[0] != rows))
    fail("dataset '" + name + "' has the wrong shape (expected " +
         (rows == any_rows ? std::string("n") : std::to_string(rows)) + " x " + std::to_string(cols) + ")");
  rows = dims[0];
  if (size_only || rows == 0) return;
  if (H5Dread(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) fail("cannot read dataset '" + name + "'");
}

std::vector<double> File::doubles(const std::string& name, std::size_t rows, std::size_t cols) const {
  std::size_t n = rows;
  read_raw(name, H5T_NATIVE_DOUBLE, nullptr, n, cols, true);
  std::vector<double> out(n * cols);
  read_raw(name, H5T_NATIVE_DOUBLE, out.data(), n, cols, false);
  return out;
}

std::vector<std::uint32_t> File::u32(const std::string& name, std::size_t rows) const {
  std::size_t n = rows;
  read_raw(name, H5T_NATIVE_UINT32, nullptr, n, 1, true);
  std::vector<std::uint32_t> out(n);
  read_raw(name, H5T_NATIVE_UINT32, out.data(), n, 1, false);
  return out;
}

std::vector<std::uint8_t> File::u8(const std::string& name, std::size_t rows) const {
  std::size_t n = rows;
  read_raw(name, H5T_NATIVE_UINT8, nullptr, n, 1, true);
  std::vector<std::uint8_t> out(n);
  read_raw(name, H5T_NATIVE_UINT8, out.data(), n, 1, false);
  return out;
}

std::string File::text(const std::string& attribute) const {
  if (H5Aexists(id_, attribute.c_str()) <= 0) fail("missing attribute '" + attribute + "'");
  Id attr{H5Aopen(id_, attribute.c_str(), H5P_DEFAULT), H5Aclose};
  Id type{H5Aget_type(attr.id), H5Tclose};
  if (attr.id < 0 || H5Tget_class(type.id) != H5T_STRING) fail("attribute '" + attribute + "' is not text");
  std::string out(H5Tget_size(type.id), '\0');
  if (H5Aread(attr.id, type.id, out.data()) < 0) fail("cannot read attribute '" + attribute + "'");
  out.resize(out.find('\0') == std::string::npos ? out.size() : out.find('\0'));
  return out;
}

}  // namespace ballast::dem::h5
