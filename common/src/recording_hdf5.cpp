// HDF5 input and output of recordings, with the C API: it reports failures as return codes, which
// lets a truncated or foreign file become a SchemaError instead of an abort or a stack dump.
#include <hdf5.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "ballast/atomic_file.h"
#include "ballast/recording.h"

namespace ballast {
namespace {

constexpr const char* kSchemaName = "ballast-recording";
constexpr int kSchemaVersion = 1;

class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

struct QuietErrors {
  QuietErrors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
const QuietErrors quiet_errors;

[[noreturn]] void fail(const std::filesystem::path& p, const std::string& what) {
  throw SchemaError(p.string() + ": " + what);
}

void write_string_attr(hid_t obj, const char* name, const std::string& value,
                       const std::filesystem::path& p) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), value.empty() ? 1 : value.size());
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(obj, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  if (!attr.ok() || H5Awrite(attr.get(), type.get(), padded.data()) < 0)
    fail(p, std::string("cannot write attribute '") + name + "'");
}

template <class T>
void write_scalar_attr(hid_t obj, const char* name, hid_t type, T value, const std::filesystem::path& p) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(obj, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.ok() || H5Awrite(attr.get(), type, &value) < 0)
    fail(p, std::string("cannot write attribute '") + name + "'");
}

std::string read_string_attr(hid_t obj, const char* name, const std::filesystem::path& p) {
  Handle attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (!attr.ok()) fail(p, std::string("missing attribute '") + name + "'");
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING) fail(p, std::string("attribute '") + name + "' is not a string");
  if (H5Tis_variable_str(type.get()) > 0) {
    char* buf = nullptr;
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.get(), H5T_VARIABLE);
    if (H5Aread(attr.get(), mem.get(), &buf) < 0 || !buf) fail(p, std::string("cannot read '") + name + "'");
    std::string s(buf);
    H5free_memory(buf);
    return s;
  }
  const size_t n = H5Tget_size(type.get());
  std::string s(n, '\0');
  if (H5Aread(attr.get(), type.get(), s.data()) < 0) fail(p, std::string("cannot read '") + name + "'");
  s.erase(std::find(s.begin(), s.end(), '\0'), s.end());
  return s;
}

template <class T>
T read_scalar_attr(hid_t obj, const char* name, hid_t type, const std::filesystem::path& p) {
  Handle attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  T value{};
  if (!attr.ok() || H5Aread(attr.get(), type, &value) < 0)
    fail(p, std::string("missing or unreadable attribute '") + name + "'");
  return value;
}

herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->push_back(name);
  return 0;
}

}  // namespace

void write_hdf5(const Recording& rec, const std::filesystem::path& path) {
  write_atomically(path, [&](const std::filesystem::path& tmp) {
    Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!file.ok()) fail(path, "cannot create HDF5 file");
    const hid_t root = file.get();
    const RecordingMeta& m = rec.meta;
    write_string_attr(root, "schema", kSchemaName, path);
    write_scalar_attr(root, "schema_version", H5T_NATIVE_INT, kSchemaVersion, path);
    write_string_attr(root, "source", to_string(m.source), path);
    write_string_attr(root, "ballast", m.ballast, path);
    write_string_attr(root, "test_kind", to_string(m.test_kind), path);
    write_scalar_attr(root, "normal_load", H5T_NATIVE_DOUBLE, m.normal_load, path);
    write_string_attr(root, "normal_load_unit", "N", path);
    write_scalar_attr(root, "repeat", H5T_NATIVE_INT, m.repeat, path);
    write_scalar_attr(root, "seed", H5T_NATIVE_UINT64, m.seed, path);
    write_string_attr(root, "parameters", m.parameters.dump(), path);
    write_string_attr(root, "code_version", m.code_version, path);
    write_string_attr(root, "note", m.note, path);

    // Creation order is tracked so channels read back in the order they were written.
    Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
    H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
    // No object time stamps: equal recordings give equal bytes, which the runner's early cutoff needs.
    H5Pset_obj_track_times(gcpl.get(), 0);
    Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    H5Pset_obj_track_times(dcpl.get(), 0);
    Handle group(H5Gcreate2(root, "channels", H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), H5Gclose);
    if (!group.ok()) fail(path, "cannot create group 'channels'");
    for (const Channel& c : rec.channels()) {
      const hsize_t n = c.values.size();
      Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
      Handle ds(H5Dcreate2(group.get(), c.name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, dcpl.get(),
                           H5P_DEFAULT),
                H5Dclose);
      if (!ds.ok() || (n > 0 && H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                                         c.values.data()) < 0))
        fail(path, "cannot write channel '" + c.name + "'");
      write_string_attr(ds.get(), "unit", c.unit, path);
    }
    if (H5Fflush(root, H5F_SCOPE_GLOBAL) < 0) fail(path, "cannot flush");
  });
}

Recording read_hdf5(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) fail(path, "no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) fail(path, "not an HDF5 file (or truncated)");
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) fail(path, "cannot open as HDF5 (truncated or damaged?)");
  const hid_t root = file.get();
  if (H5Aexists(root, "schema") <= 0 || read_string_attr(root, "schema", path) != kSchemaName)
    fail(path, "not a ballast recording (attribute schema != \"ballast-recording\")");
  const int version = read_scalar_attr<int>(root, "schema_version", H5T_NATIVE_INT, path);
  if (version != kSchemaVersion)
    fail(path, "schema_version " + std::to_string(version) + " is not supported (expected " +
                   std::to_string(kSchemaVersion) + ")");

  Recording rec;
  RecordingMeta& m = rec.meta;
  try {
    m.source = source_from_string(read_string_attr(root, "source", path));
    m.test_kind = test_kind_from_string(read_string_attr(root, "test_kind", path));
  } catch (const SchemaError& e) {
    fail(path, e.what());
  }
  m.ballast = read_string_attr(root, "ballast", path);
  m.normal_load = read_scalar_attr<double>(root, "normal_load", H5T_NATIVE_DOUBLE, path);
  m.repeat = read_scalar_attr<int>(root, "repeat", H5T_NATIVE_INT, path);
  m.seed = read_scalar_attr<std::uint64_t>(root, "seed", H5T_NATIVE_UINT64, path);
  const std::string params = read_string_attr(root, "parameters", path);
  m.parameters = nlohmann::json::parse(params, nullptr, false);
  if (m.parameters.is_discarded()) fail(path, "attribute 'parameters' is not valid JSON");
  m.code_version = read_string_attr(root, "code_version", path);
  m.note = read_string_attr(root, "note", path);

  Handle group(H5Gopen2(root, "channels", H5P_DEFAULT), H5Gclose);
  if (!group.ok()) fail(path, "missing group 'channels'");
  std::vector<std::string> names;
  if (H5Literate(group.get(), H5_INDEX_CRT_ORDER, H5_ITER_INC, nullptr, collect_name, &names) < 0) {
    names.clear();
    if (H5Literate(group.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_name, &names) < 0)
      fail(path, "cannot list channels");
  }
  for (const std::string& name : names) {
    Handle ds(H5Dopen2(group.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!ds.ok()) fail(path, "channel '" + name + "' is not a dataset");
    Handle space(H5Dget_space(ds.get()), H5Sclose);
    if (H5Sget_simple_extent_ndims(space.get()) != 1) fail(path, "channel '" + name + "' is not 1-D");
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space.get(), &n, nullptr);
    std::vector<double> values(n);
    if (n > 0 && H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
      fail(path, "cannot read channel '" + name + "' (truncated?)");
    try {
      rec.set(name, read_string_attr(ds.get(), "unit", path), std::move(values));
    } catch (const SchemaError& e) {
      fail(path, e.what());
    }
  }
  return rec;
}

}  // namespace ballast
