#pragma once
// What a checkpoint holds of one object: named arrays in an HDF5 group of checkpoint.h5
// (docs/geometry-and-output.md, "Checkpoint and restart"). A plugin saves its own members in
// Object::saveState and reads them back in Object::loadState, after its setup() has run on the
// scene's initial state; the HDF5 headers stay in the core.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace crackle {

class StateWriter {
 public:
  // `handle` is the core's HDF5 group; `where` names it in messages ("checkpoint.h5 /plugins/3").
  StateWriter(void* handle, std::string where);
  const std::string& where() const { return where_; }

  void putDoubles(const std::string& key, const double* data, std::size_t n);
  void putIntegers(const std::string& key, const std::int64_t* data, std::size_t n);
  // Trivially copyable records (a struct of doubles, std::array): their bytes, with the record size.
  void putBytes(const std::string& key, const void* data, std::size_t n, std::size_t record_size);

  template <class T>
  void array(const std::string& key, const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>, "a state array holds plain values");
    if constexpr (std::is_same_v<T, double>) {
      putDoubles(key, v.data(), v.size());
    } else if constexpr (std::is_integral_v<T> || std::is_enum_v<T>) {
      std::vector<std::int64_t> w(v.size());
      for (std::size_t i = 0; i < v.size(); ++i) w[i] = static_cast<std::int64_t>(v[i]);
      putIntegers(key, w.data(), w.size());
    } else {
      putBytes(key, v.data(), v.size(), sizeof(T));
    }
  }
  template <class T>
  void value(const std::string& key, const T& v) {
    if constexpr (std::is_same_v<T, bool>) array(key, std::vector<std::uint8_t>{v});
    else array(key, std::vector<T>{v});
  }
  // A file the object appends to as the run goes (after fflush): its length now, so that a
  // restart cuts off what was appended after this checkpoint.
  void file(const std::string& key, std::FILE* f);

 private:
  void* group_;
  std::string where_;
};

class StateReader {
 public:
  StateReader(void* handle, std::string where);
  const std::string& where() const { return where_; }
  bool has(const std::string& key) const;

  // Each throws std::runtime_error naming the group and key when the key is missing, of
  // another type, or (with `expected` >= 0) of another length.
  std::vector<double> doubles(const std::string& key, long expected = -1) const;
  std::vector<std::int64_t> integers(const std::string& key, long expected = -1) const;
  std::vector<unsigned char> bytes(const std::string& key, std::size_t record_size, long expected = -1) const;

  template <class T>
  void array(const std::string& key, std::vector<T>& v, long expected = -1) const {
    static_assert(std::is_trivially_copyable_v<T>, "a state array holds plain values");
    // Into `v` (resize, assign), so that the capacity setup() reserved stays.
    if constexpr (std::is_same_v<T, double>) {
      const std::vector<double> d = doubles(key, expected);
      v.assign(d.begin(), d.end());
    } else if constexpr (std::is_integral_v<T> || std::is_enum_v<T>) {
      const std::vector<std::int64_t> w = integers(key, expected);
      v.resize(w.size());
      for (std::size_t i = 0; i < w.size(); ++i) v[i] = static_cast<T>(w[i]);
    } else {
      const std::vector<unsigned char> b = bytes(key, sizeof(T), expected);
      v.resize(b.size() / sizeof(T));
      if (!b.empty()) std::memcpy(static_cast<void*>(v.data()), b.data(), b.size());
    }
  }
  template <class T>
  void value(const std::string& key, T& v) const {
    std::vector<std::conditional_t<std::is_same_v<T, bool>, std::uint8_t, T>> one;
    array(key, one, 1);
    v = static_cast<T>(one[0]);
  }
  // The file at `path` (in the restarted run's folder: a copy of the stopped run's) cut to the length saved under `key`
  // (what the stopped run appended after the checkpoint goes) and opened for appending. `current` (the handle setup()
  // opened, or null) is closed first.
  std::FILE* file(const std::string& key, const std::string& path, std::FILE* current) const;

 private:
  void* group_;
  std::string where_;
};

// An object's checkpointed members as one list that its saveState and loadState both walk, so
// that a member named once is saved and read back alike:
//   template <class Self, class Visit> static void stateFields(Self& self, Visit&& visit) {
//     visit("work", self.work_);                                     // a number or a flag
//     visit("wet", self.wet_, static_cast<long>(self.wet_.size()));  // an array of this length
//     visit.file("events_csv", self.file_, self.path_);              // a file it appends to
//   }
//   void saveState(StateWriter& w) const override { stateFields(*this, SaveFields{w}); }
//   void loadState(StateReader& r) override { stateFields(*this, LoadFields{r}); }
// A length is evaluated before its member is read back: the size that setup() gave it.
struct SaveFields {
  StateWriter& w;
  template <class T>
  void operator()(const std::string& key, const std::vector<T>& v, long /*expected*/ = -1) const {
    w.array(key, v);
  }
  template <class T>
  void operator()(const std::string& key, const T& v) const {
    if constexpr (std::is_array_v<T>) {  // a fixed table, flat
      using E = std::remove_all_extents_t<T>;
      const E* first = reinterpret_cast<const E*>(&v);
      w.array(key, std::vector<E>(first, first + sizeof(T) / sizeof(E)));
    } else {
      w.value(key, v);
    }
  }
  void file(const std::string& key, std::FILE* f, const std::string& /*path*/) const { w.file(key, f); }
};

struct LoadFields {
  const StateReader& r;
  template <class T>
  void operator()(const std::string& key, std::vector<T>& v, long expected = -1) const {
    r.array(key, v, expected);
  }
  template <class T>
  void operator()(const std::string& key, T& v) const {
    if constexpr (std::is_array_v<T>) {
      using E = std::remove_all_extents_t<T>;
      std::vector<E> read;
      r.array(key, read, static_cast<long>(sizeof(T) / sizeof(E)));
      std::memcpy(static_cast<void*>(&v), read.data(), sizeof(T));
    } else {
      r.value(key, v);
    }
  }
  void file(const std::string& key, std::FILE*& f, const std::string& path) const { f = r.file(key, path, f); }
};

}  // namespace crackle
