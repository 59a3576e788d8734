// SHA-256 (FIPS 180-4) of a byte string, for the emitted header's banner: the hash of the
// description it was generated from.
#pragma once

#include <string>
#include <string_view>

namespace eomgen::emit {

/// The digest as 64 lowercase hexadecimal digits.
std::string sha256_hex(std::string_view bytes);

}  // namespace eomgen::emit
