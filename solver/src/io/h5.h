#pragma once
// A thin layer over the HDF5 C API for the engine's snapshots: flat numeric datasets addressed by
// path ("clumps/position") and one JSON text attribute. Every failure throws std::runtime_error
// naming the file and the dataset.
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace ballast::dem::h5 {

class File {
 public:
  static File create(const std::filesystem::path& path);
  static File open(const std::filesystem::path& path);
  File(File&& other) noexcept;
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  ~File();

  void write(const std::string& name, const double* data, std::size_t rows, std::size_t cols);
  void write(const std::string& name, const std::uint32_t* data, std::size_t rows);
  void write(const std::string& name, const std::uint8_t* data, std::size_t rows);
  void write_text(const std::string& attribute, const std::string& text);

  // Reads a dataset of exactly rows x cols (cols 1 for vectors); rows == npos accepts any row count.
  static constexpr std::size_t any_rows = static_cast<std::size_t>(-1);
  std::vector<double> doubles(const std::string& name, std::size_t rows, std::size_t cols) const;
  std::vector<std::uint32_t> u32(const std::string& name, std::size_t rows) const;
  std::vector<std::uint8_t> u8(const std::string& name, std::size_t rows) const;
  std::string text(const std::string& attribute) const;

 private:
  File(hid_t id, std::filesystem::path path) : id_(id), path_(std::move(path)) {}
  void write_raw(const std::string& name, hid_t type, const void* data, std::size_t rows, std::size_t cols);
  void read_raw(const std::string& name, hid_t type, void* data, std::size_t& rows, std::size_t cols,
                bool size_only) const;
  [[noreturn]] void fail(const std::string& what) const;
  hid_t id_;
  std::filesystem::path path_;
};

}  // namespace ballast::dem::h5
