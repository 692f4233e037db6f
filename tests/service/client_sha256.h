#pragma once
// SHA-256 straight from OpenSSL's one-shot EVP_Digest, as a client would compute it: the
// independent reference for the hashes the server (service/server/sha256.cpp) and the submit
// client's download check report.
#include <openssl/evp.h>

#include <cstdio>
#include <string>

namespace spectra::test {

inline std::string client_sha256(const std::string& bytes) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  EVP_Digest(bytes.data(), bytes.size(), md, &len, EVP_sha256(), nullptr);
  std::string hex;
  char b[3];
  for (unsigned i = 0; i < len; ++i) std::snprintf(b, sizeof b, "%02x", md[i]), hex += b;
  return hex;
}

}  // namespace spectra::test
