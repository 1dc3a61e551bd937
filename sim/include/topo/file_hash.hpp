// SHA-256 of files and texts, for the provenance lines of generated files.
#pragma once

#include <string>

namespace topo {

// Lower-case hex SHA-256 of a file's bytes; throws std::runtime_error naming the file if it
// cannot be read.
std::string sha256_file(const std::string& path);

// Lower-case hex SHA-256 of a text's bytes.
std::string sha256_text(const std::string& text);

// `path` relative to `root` when it lies below it, else unchanged.
std::string relative_to(const std::string& path, const std::string& root);

}  // namespace topo
