#pragma once
// Whole text files in one call, and the text of an optional number in a table cell.

#include <optional>
#include <string>

namespace xquad {

/// Writes `text` to `path` as is (binary: no newline translation); throws std::runtime_error naming the path.
void WriteTextFile(const std::string& path, const std::string& text);

/// The whole file at `path`; throws std::runtime_error naming the path when it cannot be read.
std::string ReadTextFile(const std::string& path);

/// A CSV cell of an optional number: shortest round-trip text, empty when absent.
std::string ShortestOrEmpty(const std::optional<double>& v);

}  // namespace xquad
