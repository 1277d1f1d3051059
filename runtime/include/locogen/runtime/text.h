// Text shared by the runtime, the generator and the CLI: the project's one exact number format
// and the helpers of diagnostics.
#pragma once

#include <string>

namespace locogen::runtime {

/// `v` in its shortest form that reads back exactly (std::to_chars: the fewest significant
/// digits that round-trip, fixed or scientific notation, whichever is shorter): 0.1 is "0.1",
/// 0.05225 is "0.05225", 2.0 is "2", 1e-5 is "1e-05", -0.0 is "-0", and non-finite values print as
/// "nan", "-nan", "inf" or "-inf". Every machine-readable number locogen writes (JSON, CSV, plot
/// data, C++ literals) uses it.
std::string FormatNumber(double v);

/// A byte in hex: 0x09, 0xc3.
std::string HexByte(unsigned char byte);

/// A character for messages: "'c'" for printable ASCII, else "byte 0xNN".
std::string DescribeChar(char c);

}  // namespace locogen::runtime
