#pragma once
// SHA-256 (FIPS 180-4) of bytes, as 64 lowercase hex digits: the whole-file hash that
// image delivery sends with every chunk and the station checks after reassembly
// (core/image_chunk.hpp). OpenSSL's EVP digest underneath, kept out of this header.
// Pure computation: no I/O; a caller hashing a file feeds it the file's bytes.

#include <memory>
#include <string>
#include <string_view>

namespace fg {

class Sha256 {
  public:
    Sha256();
    ~Sha256();
    Sha256(Sha256&&) noexcept;
    Sha256& operator=(Sha256&&) noexcept;

    void update(std::string_view bytes);
    /// The digest of everything updated so far; the hash starts again empty after it.
    std::string hex_digest();

  private:
    struct Context;
    std::unique_ptr<Context> ctx_;
};

/// SHA-256 of `bytes` in one call.
std::string sha256_hex(std::string_view bytes);

/// 64 lowercase hex digits (what hex_digest returns).
bool is_sha256_hex(std::string_view text);

}  // namespace fg
