#include "general_format.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace magsim {
namespace {

// The fast path stores digit bytes assembled in 64-bit words, first character in the lowest byte.
static_assert(std::endian::native == std::endian::little, "FormatGeneral's fast path assumes little-endian");

constexpr int kMaxFastDigits = 9;  // the digits fit one byte plus one 64-bit word

/// 10^0 … 10^22: every power of ten that binary64 holds exactly.
constexpr double kExactPow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                    1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr int kMaxExactShift = 22;
constexpr std::uint32_t kPow10U32[10] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000, 1000000000};

/// 10^k for k = kMinFastExponent … kMaxFastExponent + 1, correctly rounded: only used to pick the
/// decimal exponent, which the rounded digits then confirm.
constexpr int kMinFastExponent = -22;
constexpr int kMaxFastExponent = 30;
constexpr double kPow10[] = {
    1e-22, 1e-21, 1e-20, 1e-19, 1e-18, 1e-17, 1e-16, 1e-15, 1e-14, 1e-13, 1e-12, 1e-11, 1e-10,
    1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7,
    1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22, 1e23,
    1e24, 1e25, 1e26, 1e27, 1e28, 1e29, 1e30, 1e31};

constexpr char kDigitPairs[] =
    "0001020304050607080910111213141516171819"
    "2021222324252627282930313233343536373839"
    "4041424344454647484950515253545556575859"
    "6061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

char* ExactFormat(char* first, double value, int digits) {
  return std::to_chars(first, first + kMaxGeneralChars, value, std::chars_format::general, digits).ptr;
}

/// The 8 decimal digits of n < 10^8 as byte values 0–9, most significant in the lowest byte:
/// split into 4-, 2- and 1-digit lanes, each step one multiply–shift per lane (the lanes never
/// carry into each other: 9999·10486 < 2^32 and 99·103 < 2^16).
std::uint64_t EightDigitBytes(std::uint32_t n) {
  std::uint64_t v = (n / 10000) | (static_cast<std::uint64_t>(n % 10000) << 32);
  const std::uint64_t hundreds = ((v * 10486) >> 20) & 0x0000007F0000007FULL;  // lane / 100
  v = hundreds | ((v - hundreds * 100) << 16);
  const std::uint64_t tens = ((v * 103) >> 10) & 0x000F000F000F000FULL;  // lane / 10
  return tens | ((v - tens * 10) << 8);
}

constexpr std::uint64_t kAsciiZeros = 0x3030303030303030ULL;

/// FormatGeneral; inline here so that FormatGeneralRow's loop carries no call per number.
inline char* FormatOne(char* first, double value, int digits) {
  if (digits < 1 || digits > kMaxFastDigits) return ExactFormat(first, value, digits);
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(value);
  char* p = first;
  *p = '-';
  p += bits >> 63;  // the sign, without a branch
  const double a = std::fabs(value);
  if (a == 0.0) {  // "0" or "-0"
    *p = '0';
    return p + 1;
  }

  // Decimal exponent x (10^x ≤ a < 10^(x+1)): floor(e2·log10 2) from the binary exponent
  // (78913 / 2^18 ≈ log10 2) is x or x − 1; one comparison decides which. NaN, infinity and
  // subnormals fall outside the table's range.
  const int e2 = static_cast<int>((bits >> 52) & 0x7ff) - 1023;
  int x = (e2 * 78913) >> 18;
  if (x < kMinFastExponent || x > kMaxFastExponent) {
    if (std::isnan(value)) {  // "nan" or "-nan", as glibc prints it; common in the ideal loop's log
      std::memcpy(p, "nan", 3);
      return p + 3;
    }
    return ExactFormat(first, value, digits);
  }
  x += a >= kPow10[x + 1 - kMinFastExponent] ? 1 : 0;
  const int shift = digits - 1 - x;
  if (shift > kMaxExactShift || -shift > kMaxExactShift) return ExactFormat(first, value, digits);
  // One correctly rounded operation with an exact power of ten: the error is at most half an ulp.
  const double scaled = shift >= 0 ? a * kExactPow10[shift] : a / kExactPow10[-shift];

  // Round to an integer of `digits` digits. Unless the fraction of `scaled` lies within one ulp of
  // one half, the exact product rounds the same way; ties and near-ties, a carry into the next
  // power of ten (9.99…95 → 10) and an exponent picked wrongly at a power of ten take the exact path.
  const auto whole = static_cast<std::int64_t>(scaled);
  const double fraction = scaled - static_cast<double>(whole);
  const auto n = static_cast<std::uint32_t>(whole + (fraction > 0.5 ? 1 : 0));
  if (std::fabs(fraction - 0.5) <= scaled * 0x1p-52 || n < kPow10U32[digits - 1] || n >= kPow10U32[digits]) {
    return ExactFormat(first, value, digits);
  }

  // Padded to 9 digits (the padding zeros are trailing zeros, which %g drops anyway): the first
  // digit, then 8 more as bytes of one word. Trailing zero digits are its high zero bytes.
  const std::uint32_t n9 = n * kPow10U32[kMaxFastDigits - digits];
  const char lead = static_cast<char>('0' + n9 / 100000000);
  const std::uint64_t rest = EightDigitBytes(n9 % 100000000);
  const int significant = 9 - std::countl_zero(rest) / 8;  // digits up to the last nonzero one
  const std::uint64_t rest_ascii = rest + kAsciiZeros;

  // %g: fixed notation when −4 ≤ x < digits, else d.ddde±XX. Stores may overlap and may run past
  // the returned end (the caller provides kMaxGeneralChars bytes).
  if (x >= 0 && x < digits) {  // d[0..x] '.' d[x+1..]
    p[0] = lead;
    std::memcpy(p + 1, &rest_ascii, 8);
    p[x + 1] = '.';
    const std::uint64_t fraction_digits = x < 8 ? rest_ascii >> (8 * x) : 0;
    std::memcpy(p + x + 2, &fraction_digits, 8);
    return p + (significant > x + 1 ? significant + 1 : x + 1);
  }
  if (x < 0 && x >= -4) {  // "0." then −x−1 zeros, then the digits
    std::memcpy(p, "0.000000", 8);
    p[1 - x] = lead;
    std::memcpy(p + 2 - x, &rest_ascii, 8);
    return p + 1 - x + significant;
  }
  p[0] = lead;  // scientific; |x| ≤ kMaxFastExponent < 100: two exponent digits
  p[1] = '.';
  std::memcpy(p + 2, &rest_ascii, 8);
  p += significant > 1 ? significant + 1 : 1;
  p[0] = 'e';
  p[1] = x < 0 ? '-' : '+';
  std::memcpy(p + 2, kDigitPairs + 2 * (x < 0 ? -x : x), 2);
  return p + 4;
}

}  // namespace

std::string FormatDouble(double value) {
  char buf[32];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, value);
  return ec == std::errc() ? std::string(buf, ptr) : std::string("nan");
}

char* FormatGeneral(char* first, double value, int digits) { return FormatOne(first, value, digits); }

char* FormatGeneralRow(char* first, std::span<const double> values, int digits) {
  char* p = first;
  for (double v : values) {
    p = FormatOne(p, v, digits);
    *p++ = ',';
  }
  if (!values.empty()) --p;  // the last separator becomes the line end
  *p++ = '\n';
  return p;
}

}  // namespace magsim
