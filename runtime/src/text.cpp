#include "locogen/runtime/text.h"

#include <charconv>

namespace locogen::runtime {

std::string FormatNumber(double v) {
  char buf[40];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  return std::string(buf, r.ptr);
}

std::string HexByte(unsigned char byte) {
  static constexpr char kHex[] = "0123456789abcdef";
  return std::string("0x") + kHex[byte >> 4] + kHex[byte & 0xf];
}

std::string DescribeChar(char c) {
  const auto byte = static_cast<unsigned char>(c);
  if (byte < 0x20 || byte >= 0x7f) return "byte " + HexByte(byte);
  return std::string("'") + c + "'";
}

}  // namespace locogen::runtime
