#include "io/text_file.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "config/input_error.h"
#include "io/csv.h"

namespace xquad {

void WriteTextFile(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  f.close();
  if (!f) throw EnvironmentError("cannot write " + path);
}

std::string ReadTextFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << f.rdbuf();
  if (f.bad()) throw std::runtime_error("cannot read " + path);
  return text.str();
}

std::string ShortestOrEmpty(const std::optional<double>& v) { return v ? FormatShortest(*v) : std::string(); }

}  // namespace xquad
