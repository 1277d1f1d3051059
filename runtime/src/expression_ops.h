// The operations of the expression language's postfix stack program, shared by the parser
// (expression.cpp, which compiles into it) and the evaluator (expression_eval.cpp).
#pragma once

#include <cstdint>

namespace locogen::runtime::expression_ops {

// The binary operations are the contiguous range kAdd .. kRPow (expression_eval.cpp's IsBinary).
enum Op : std::uint8_t {
  kConst,
  kVar,
  kNeg,
  kAdd,
  kSub,
  kRSub,  // operands pushed in reverse order: top - below
  kMul,
  kDiv,
  kRDiv,
  kPow,
  kRPow,
  kSin,
  kCos,
  kTan,
  kExp,
  kSqrt,
  kAbs,
};

}  // namespace locogen::runtime::expression_ops
