#include "number_format.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace magsim {
namespace {

// 10^k for k = −340 … 340, built once from exact integer powers (pow() rounds differently on some
// libm versions, and the table keeps the formatting reproducible across machines).
struct PowerTable {
  std::array<long double, 681> p;
  PowerTable() {
    p[340] = 1.0L;
    for (int k = 1; k <= 340; ++k) {
      p[340 + k] = p[340 + k - 1] * 10.0L;
      p[340 - k] = p[340 - k + 1] / 10.0L;
    }
  }
  long double operator()(int k) const { return p[static_cast<std::size_t>(k + 340)]; }
};
const PowerTable kPow10;

char* WriteDigits(char* end, std::uint64_t v, int count) {
  for (int i = 0; i < count; ++i) {
    *--end = static_cast<char>('0' + v % 10);
    v /= 10;
  }
  return end;
}

}  // namespace

void AppendNumber9(std::string& out, double value) {
  if (std::isnan(value)) {
    out += "nan";
    return;
  }
  if (std::isinf(value)) {
    out += value > 0 ? "inf" : "-inf";
    return;
  }
  char buf[32];
  char* p = buf;
  if (std::signbit(value) && value != 0.0) *p++ = '-';
  const double a = std::fabs(value);
  if (a == std::floor(a) && a < 1e15) {
    char digits[20];
    char* end = digits + sizeof digits;
    char* start = end;
    auto v = static_cast<std::uint64_t>(a);
    do {
      *--start = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v != 0);
    std::memcpy(p, start, static_cast<std::size_t>(end - start));
    out.append(buf, static_cast<std::size_t>(p - buf + (end - start)));
    return;
  }
  int e10 = static_cast<int>(std::floor(std::log10(a)));
  auto mantissa = static_cast<std::uint64_t>(std::llround(static_cast<long double>(a) * kPow10(8 - e10)));
  if (mantissa >= 1000000000ULL) {  // rounding carried into a tenth digit, or log10 was one low
    ++e10;
    mantissa = static_cast<std::uint64_t>(std::llround(static_cast<long double>(a) * kPow10(8 - e10)));
  } else if (mantissa < 100000000ULL) {  // log10 was one high
    --e10;
    mantissa = static_cast<std::uint64_t>(std::llround(static_cast<long double>(a) * kPow10(8 - e10)));
  }
  int digits = 9;
  while (digits > 1 && mantissa % 10 == 0) {
    mantissa /= 10;
    --digits;
  }
  char tmp[16];
  char* end = tmp + sizeof tmp;
  char* start = WriteDigits(end, mantissa, digits);
  *p++ = *start++;
  if (start < end) {
    *p++ = '.';
    while (start < end) *p++ = *start++;
  }
  *p++ = 'e';
  *p++ = e10 < 0 ? '-' : '+';
  const int ae = std::abs(e10);
  if (ae >= 100) *p++ = static_cast<char>('0' + ae / 100);
  *p++ = static_cast<char>('0' + ae / 10 % 10);
  *p++ = static_cast<char>('0' + ae % 10);
  out.append(buf, static_cast<std::size_t>(p - buf));
}

}  // namespace magsim
