#include "topo/file_hash.hpp"

#include <openssl/evp.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace topo {

namespace {

std::string sha256_hex(const char* data, std::size_t size, const std::string& what) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (!EVP_Digest(data, size, digest, &length, EVP_sha256(), nullptr))
    throw std::runtime_error(what + ": SHA-256 failed");
  std::ostringstream hex;
  for (unsigned int i = 0; i < length; ++i) {
    static const char* digits = "0123456789abcdef";
    hex << digits[digest[i] >> 4] << digits[digest[i] & 15];
  }
  return hex.str();
}

}  // namespace

std::string sha256_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read");
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  return sha256_hex(bytes.data(), bytes.size(), path);
}

std::string sha256_text(const std::string& text) {
  return sha256_hex(text.data(), text.size(), "text");
}

std::string relative_to(const std::string& path, const std::string& root) {
  namespace fs = std::filesystem;
  const fs::path p = fs::weakly_canonical(path);
  const fs::path r = fs::weakly_canonical(root);
  const fs::path rel = p.lexically_relative(r);
  if (rel.empty() || *rel.begin() == "..") return path;
  return rel.generic_string();
}

}  // namespace topo
