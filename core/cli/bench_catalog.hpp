#pragma once
// crackle bench's catalogue case: the memory and speed of reading a large event catalogue.
#include <cstddef>
#include <nlohmann/json.hpp>

namespace crackle::cli {

// Writes a field-like catalogue of `rows` events (time, x, y, z, magnitude) to a temporary file
// and reads it in a child process, whose peak resident memory is its own: the peak beyond the
// catalogue's columns, per event, is what the reader costs (bounded at about 100 B).
nlohmann::json benchCatalogRead(std::size_t rows);

}  // namespace crackle::cli
