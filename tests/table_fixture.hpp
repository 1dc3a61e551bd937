// A private copy of the project's table files in a fresh temporary directory, for tests that
// break one line and check what the loader or the tool says about it.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "topo/tables.hpp"

namespace topo_test {

class TableFixture {
 public:
  TableFixture() {
    std::string pattern = (std::filesystem::temp_directory_path() / "topo-tables-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    dir_ = pattern;
    const topo::TableFiles project = topo::TableFiles::project_defaults();
    for (const std::string& source : {project.geometry, project.az_bins, project.selection}) {
      std::filesystem::copy_file(source, dir_ / std::filesystem::path(source).filename());
    }
  }
  ~TableFixture() {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  TableFixture(const TableFixture&) = delete;
  TableFixture& operator=(const TableFixture&) = delete;

  std::string dir() const { return dir_.string(); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  topo::TableFiles files() const { return topo::TableFiles::in_dir(dir()); }

  // 1-based number of the line whose words equal those of `line` (blanks do not matter).
  int line_of(const std::string& name, const std::string& line) const {
    const auto lines = read(name);
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (words(lines[i]) == words(line)) return static_cast<int>(i) + 1;
    }
    throw std::runtime_error("fixture: no line '" + line + "' in " + name);
  }

  // Replaces that line; returns its number.
  int replace_line(const std::string& name, const std::string& line,
                   const std::string& replacement) {
    const int number = line_of(name, line);
    auto lines = read(name);
    lines[static_cast<std::size_t>(number) - 1] = replacement;
    write_lines(name, lines);
    return number;
  }

  // Removes that line (later lines move up by one); returns its former number.
  int delete_line(const std::string& name, const std::string& line) {
    const int number = line_of(name, line);
    auto lines = read(name);
    lines.erase(lines.begin() + (number - 1));
    write_lines(name, lines);
    return number;
  }

  void write(const std::string& name, const std::string& content) {
    std::ofstream(path(name), std::ios::trunc) << content;
  }

 private:
  static std::vector<std::string> words(const std::string& text) {
    std::istringstream stream(text);
    std::vector<std::string> result;
    for (std::string word; stream >> word;) result.push_back(word);
    return result;
  }

  std::vector<std::string> read(const std::string& name) const {
    std::ifstream in(path(name));
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }

  void write_lines(const std::string& name, const std::vector<std::string>& lines) {
    std::ofstream out(path(name), std::ios::trunc);
    for (const auto& line : lines) out << line << "\n";
  }

  std::filesystem::path dir_;
};

}  // namespace topo_test
