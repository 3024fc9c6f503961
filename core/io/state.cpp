// StateWriter and StateReader: named arrays of one object in an HDF5 group of checkpoint.h5.
#include "crackle/state.hpp"

#include <H5Cpp.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <stdexcept>

#include "crackle/checksum.hpp"
#include "crackle/error.hpp"

namespace crackle {
namespace {

H5::Group& groupOf(void* handle) { return *static_cast<H5::Group*>(handle); }

template <class T>
void writeArray(H5::Group& g, const std::string& key, const H5::PredType& type, const T* data, std::size_t n) {
  const hsize_t dims[1] = {static_cast<hsize_t>(n)};
  H5::DataSet set = g.createDataSet(key, type, H5::DataSpace(1, dims));
  if (n > 0) set.write(data, type);
  set.close();  // a failure throws here
}

}  // namespace

StateWriter::StateWriter(void* handle, std::string where) : group_(handle), where_(std::move(where)) {}

void StateWriter::putDoubles(const std::string& key, const double* data, std::size_t n) {
  writeArray(groupOf(group_), key, H5::PredType::NATIVE_DOUBLE, data, n);
}

void StateWriter::putIntegers(const std::string& key, const std::int64_t* data, std::size_t n) {
  writeArray(groupOf(group_), key, H5::PredType::NATIVE_INT64, data, n);
}

void StateWriter::putBytes(const std::string& key, const void* data, std::size_t n, std::size_t record_size) {
  H5::Group& g = groupOf(group_);
  writeArray(g, key, H5::PredType::NATIVE_UINT8, static_cast<const unsigned char*>(data), n * record_size);
  const std::int64_t size = static_cast<std::int64_t>(record_size);
  H5::DataSet set = g.openDataSet(key);
  set.createAttribute("record_size", H5::PredType::NATIVE_INT64, H5::DataSpace(H5S_SCALAR))
      .write(H5::PredType::NATIVE_INT64, &size);
}

void StateWriter::file(const std::string& key, std::FILE* f) {
  long length = -1;  // no file (a run without an output folder)
  if (f) {
    std::fflush(f);
    length = std::ftell(f);
  }
  value(key, length);
  if (!f || length < 0) return;
  // What the file holds now, so that a restart refuses a copy that lost or changed it: its name
  // (in the run folder), its lines and their checksum (read through /proc, as `f` only writes).
  const std::string self = "/proc/self/fd/" + std::to_string(fileno(f));
  std::error_code ec;
  const std::filesystem::path target = std::filesystem::read_symlink(self, ec);
  std::uint64_t hash = 0;
  long lines = 0;
  if (ec || !filePrefix(self, length, hash, lines)) return;  // not Linux: the length alone is checked
  H5::DataSet set = groupOf(group_).openDataSet(key);
  const std::string name = target.filename().string();
  const H5::StrType text(H5::PredType::C_S1, std::max<std::size_t>(name.size(), 1));
  set.createAttribute("file", text, H5::DataSpace(H5S_SCALAR)).write(text, name);
  const std::int64_t n = lines;
  set.createAttribute("lines", H5::PredType::NATIVE_INT64, H5::DataSpace(H5S_SCALAR))
      .write(H5::PredType::NATIVE_INT64, &n);
  set.createAttribute("prefix_fnv1a64", H5::PredType::NATIVE_UINT64, H5::DataSpace(H5S_SCALAR))
      .write(H5::PredType::NATIVE_UINT64, &hash);
}

StateReader::StateReader(void* handle, std::string where) : group_(handle), where_(std::move(where)) {}

bool StateReader::has(const std::string& key) const { return groupOf(group_).nameExists(key); }

namespace {

// The dataset `key` as a 1-D array of `type`, checked.
template <class T>
std::vector<T> readArray(H5::Group& g, const std::string& where, const std::string& key, H5T_class_t cls,
                         std::size_t size, const H5::PredType& type, long expected) {
  auto fail = [&](const std::string& why) -> std::runtime_error {
    return std::runtime_error(where + ": '" + key + "' " + why +
                              " (a checkpoint of another crackle version, or a damaged file)");
  };
  if (!g.nameExists(key)) throw fail("is missing");
  H5::DataSet set = g.openDataSet(key);
  const H5::DataType t = set.getDataType();
  if (t.getClass() != cls || t.getSize() != size) throw fail("is of another type");
  H5::DataSpace space = set.getSpace();
  if (space.getSimpleExtentNdims() != 1) throw fail("is not a 1-D array");
  hsize_t n = 0;
  space.getSimpleExtentDims(&n);
  if (expected >= 0 && n != static_cast<hsize_t>(expected))
    throw fail("holds " + std::to_string(n) + " values where " + std::to_string(expected) + " are expected");
  std::vector<T> out(static_cast<std::size_t>(n));
  if (n > 0) set.read(out.data(), type);
  return out;
}

}  // namespace

std::vector<double> StateReader::doubles(const std::string& key, long expected) const {
  return readArray<double>(groupOf(group_), where_, key, H5T_FLOAT, sizeof(double), H5::PredType::NATIVE_DOUBLE,
                           expected);
}

std::vector<std::int64_t> StateReader::integers(const std::string& key, long expected) const {
  return readArray<std::int64_t>(groupOf(group_), where_, key, H5T_INTEGER, sizeof(std::int64_t),
                                 H5::PredType::NATIVE_INT64, expected);
}

std::vector<unsigned char> StateReader::bytes(const std::string& key, std::size_t record_size, long expected) const {
  H5::Group& g = groupOf(group_);
  std::vector<unsigned char> b =
      readArray<unsigned char>(g, where_, key, H5T_INTEGER, 1, H5::PredType::NATIVE_UINT8,
                               expected >= 0 ? expected * static_cast<long>(record_size) : -1);
  std::int64_t size = 0;
  H5::DataSet set = g.openDataSet(key);
  if (set.attrExists("record_size")) set.openAttribute("record_size").read(H5::PredType::NATIVE_INT64, &size);
  if (size != static_cast<std::int64_t>(record_size))
    throw std::runtime_error(where_ + ": '" + key + "' holds records of " + std::to_string(size) + " bytes where " +
                             std::to_string(record_size) + " are expected (a checkpoint of another crackle build)");
  return b;
}

std::FILE* StateReader::file(const std::string& key, const std::string& path, std::FILE* current) const {
  long length = 0;
  value(key, length);
  if (length < 0) {
    if (current) std::fclose(current);
    return nullptr;
  }
  // `current` stays open (the caller's to close) until the file is checked and open: a refusal
  // leaves the caller's handle as it was.
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size < static_cast<std::uintmax_t>(length))
    throw InputError(Place{path}, (ec ? "is missing; it had " + std::to_string(length) + " bytes"
                                      : "holds " + std::to_string(size) + " bytes, fewer than the " +
                                            std::to_string(length) + " it had") +
                                      " at the checkpoint: --restart takes the stopped run's folder as it was left");
  if (::truncate(path.c_str(), static_cast<off_t>(length)) != 0)
    throw std::runtime_error(path + ": cannot cut to the checkpoint's " + std::to_string(length) +
                             " bytes: " + std::strerror(errno));
  std::FILE* f = std::fopen(path.c_str(), "a");
  if (!f) throw std::runtime_error(path + ": cannot open to append: " + std::strerror(errno));
  if (current) std::fclose(current);
  return f;
}

}  // namespace crackle
