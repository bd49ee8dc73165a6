#include "report/content_digest.hpp"

#include <openssl/evp.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

namespace buoysim {
namespace {

struct DigestContextDeleter {
  void operator()(EVP_MD_CTX* context) const { EVP_MD_CTX_free(context); }
};
using DigestContext = std::unique_ptr<EVP_MD_CTX, DigestContextDeleter>;

DigestContext newSha256() {
  DigestContext context(EVP_MD_CTX_new());
  if (!context || EVP_DigestInit_ex(context.get(), EVP_sha256(), nullptr) != 1) {
    throw std::runtime_error("SHA-256: libcrypto could not start a digest");
  }
  return context;
}

void update(EVP_MD_CTX* context, const char* bytes, std::size_t size) {
  if (EVP_DigestUpdate(context, bytes, size) != 1) throw std::runtime_error("SHA-256: libcrypto failed");
}

std::string finishHex(EVP_MD_CTX* context) {
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  if (EVP_DigestFinal_ex(context, digest.data(), &length) != 1) throw std::runtime_error("SHA-256: libcrypto failed");
  std::string hex;
  for (unsigned int i = 0; i < length; ++i) hex += fmt::format("{:02x}", digest[i]);
  return hex;
}

std::runtime_error unreadable(const std::filesystem::path& path, int error) {
  return std::runtime_error(fmt::format("cannot read '{}': {}", path.string(), std::strerror(error)));
}

}  // namespace

std::string sha256Hex(std::string_view bytes) {
  DigestContext context = newSha256();
  update(context.get(), bytes.data(), bytes.size());
  return finishHex(context.get());
}

std::string sha256HexOfFile(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw unreadable(path, errno);
  DigestContext context = newSha256();
  std::array<char, 1 << 16> buffer{};
  while (file) {
    file.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    update(context.get(), buffer.data(), static_cast<std::size_t>(file.gcount()));
  }
  if (file.bad()) throw unreadable(path, errno);
  return finishHex(context.get());
}

std::string base64(std::string_view bytes) {
  // EVP_EncodeBlock counts in int; a report embeds videos of tens of MB, not GB.
  if (bytes.size() > (std::size_t{1} << 30)) {
    throw std::runtime_error(fmt::format("base64: {} bytes are too many to embed in a document", bytes.size()));
  }
  // EVP_EncodeBlock writes 4 characters per 3 bytes (the last group padded) and a NUL.
  std::string encoded(4 * ((bytes.size() + 2) / 3) + 1, '\0');
  const int written = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(encoded.data()),
                                      reinterpret_cast<const unsigned char*>(bytes.data()),
                                      static_cast<int>(bytes.size()));
  if (written < 0) throw std::runtime_error("base64: libcrypto failed");
  encoded.resize(static_cast<std::size_t>(written));
  return encoded;
}

std::string dataUri(std::string_view mimeType, std::string_view bytes) {
  return fmt::format("data:{};base64,{}", mimeType, base64(bytes));
}

std::string readFileBytes(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw unreadable(path, errno);
  std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.bad()) throw unreadable(path, errno);
  return bytes;
}

}  // namespace buoysim
