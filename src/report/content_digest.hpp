// What the report records of its inputs and embeds of its media, with OpenSSL's libcrypto:
// the SHA-256 of a file (FIPS 180-4), so that a reviewer can tell which assessment file the
// document came from, and base64 (RFC 4648, no line breaks) for a data: URI.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace buoysim {

// Lowercase hex, 64 digits. Throws std::runtime_error naming the file when it cannot be read.
std::string sha256HexOfFile(const std::filesystem::path& path);
std::string sha256Hex(std::string_view bytes);

std::string base64(std::string_view bytes);
// "data:<mimeType>;base64,<base64(bytes)>"
std::string dataUri(std::string_view mimeType, std::string_view bytes);

// The whole file as bytes; throws std::runtime_error naming it when it cannot be read.
std::string readFileBytes(const std::filesystem::path& path);

}  // namespace buoysim
