#pragma once
// SHA-256 (FIPS 180-4) as lower-case hex, through OpenSSL's EVP interface: the one digest of the
// service, the `spectra submit` client and the sweep commands (results, uploads, plans).
#include <cstddef>
#include <memory>
#include <string>

namespace spectra::service {

// Incremental: update() any number of times, then hex() once. std::runtime_error when OpenSSL
// fails.
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  void update(const void* data, size_t size);
  void update(const std::string& bytes) { update(bytes.data(), bytes.size()); }
  std::string hex();

 private:
  struct Ctx;
  std::unique_ptr<Ctx> ctx_;
};

std::string sha256_hex(const std::string& bytes);
// Of a whole file; std::runtime_error when it cannot be read.
std::string sha256_hex_file(const std::string& path);

}  // namespace spectra::service
