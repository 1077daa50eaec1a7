#pragma once
// The hot path of reading a number from text, inline so that a reader's row loop (formats'
// RowParser) compiles it in place: the call per field across the libraries was 7-9% of reading
// a dump (bench_read on one thread, 10^4 grains x 100 frames, against a build with LTO).
// Exact: what it does not convert exactly it leaves to std::from_chars (number_format.cpp).
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <limits>

namespace kin {

namespace decimal {

// Powers of ten that are exact doubles.
inline constexpr double kExactPowers[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                            1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
inline constexpr std::uint64_t kPowersOfTen[9] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};

inline bool is_blank(char c) { return c == ' ' || c == '\t'; }

// The leading run of decimal digits in the 8 bytes at p (little-endian, first byte lowest):
// the count, and the digits' value. A byte is not a digit when it is below '0' (the
// subtraction borrows into its high bit) or above '9' (the addition carries into it);
// borrows and carries only move to later bytes, so the first non-digit is found right.
struct DigitRun {
  int count;
  std::uint64_t value;
};

[[gnu::always_inline]] inline DigitRun eight_digit_run(const char* p) {
  std::uint64_t chunk;
  std::memcpy(&chunk, p, 8);
  if constexpr (std::endian::native == std::endian::big) chunk = __builtin_bswap64(chunk);
  const std::uint64_t not_digit = ((chunk + 0x4646464646464646) | (chunk - 0x3030303030303030)) & 0x8080808080808080;
  const int count = std::countr_zero(not_digit) >> 3;  // 8 when every byte is a digit
  if (count == 0) return {0, 0};
  // The digits moved to the top bytes, zeros (leading zero digits) below them, then paired
  // up: 8 one-digit bytes -> 4 two-digit -> 2 four-digit -> the number.
  std::uint64_t d = (chunk - 0x3030303030303030) << (8 * (8 - count));
  d = (d * 10 + (d >> 8)) & 0x00FF00FF00FF00FF;
  d = (d * 100 + (d >> 16)) & 0x0000FFFF0000FFFF;
  d = (d * 10000 + (d >> 32)) & 0xFFFFFFFF;
  return {count, d};
}

// Appends the run of digits at p to mantissa (wrapping past 19 digits: the caller counts
// them) and returns its end. Eight at a time where 8 bytes remain: one digit at a time is a
// chain of multiply-adds, 4 cycles a digit, and was half of reading a dump.
[[gnu::always_inline]] inline const char* append_digits(const char* p, const char* last, std::uint64_t& mantissa) {
  while (last - p >= 8) {
    const DigitRun run = eight_digit_run(p);
    if (run.count == 0) return p;
    mantissa = mantissa * kPowersOfTen[run.count] + run.value;
    p += run.count;
    if (run.count < 8) return p;
  }
  while (p < last && static_cast<unsigned>(*p - '0') < 10) mantissa = mantissa * 10 + static_cast<unsigned>(*p++ - '0');
  return p;
}

// The mantissa times ten to the exponent, rounded once, when that can be done exactly in
// hardware: in double arithmetic (Clinger's fast path) when the mantissa is below 2^53 and
// the power within 10^+-22; else, where long double has a 64-bit significand (x87), in it:
// a mantissa below 10^19 and 10^+-27 are exact there, so the product or quotient is rounded
// once to 64 bits, and rounding that to 53 gives the correctly rounded double unless it lands
// exactly on a midpoint between two doubles (rounding to 64 bits cannot cross a midpoint,
// which 64 bits represent). False when neither applies: std::from_chars decides. Shortest
// round-trip text has up to 17 digits, past 2^53: from_chars read it again, 30% of reading
// a full-precision file.
[[gnu::always_inline]] inline bool scale_exactly(std::uint64_t mantissa, int exponent, double& v) {
  if (mantissa == 0) {
    v = 0.0;
    return true;
  }
  if (mantissa <= (std::uint64_t{1} << 53) && exponent >= -22 && exponent <= 22) {
    const auto m = static_cast<double>(mantissa);  // exact below 2^53
    v = exponent < 0 ? m / kExactPowers[-exponent] : m * kExactPowers[exponent];
    return true;
  }
#if defined(__x86_64__) || defined(__i386__)
  if constexpr (std::numeric_limits<long double>::digits == 64) {
    static constexpr long double kPowers[28] = {1e0L,  1e1L,  1e2L,  1e3L,  1e4L,  1e5L,  1e6L,  1e7L,  1e8L,  1e9L,
                                                1e10L, 1e11L, 1e12L, 1e13L, 1e14L, 1e15L, 1e16L, 1e17L, 1e18L, 1e19L,
                                                1e20L, 1e21L, 1e22L, 1e23L, 1e24L, 1e25L, 1e26L, 1e27L};
    if (exponent < -27 || exponent > 27) return false;
    const auto m = static_cast<long double>(mantissa);
    const long double x = exponent < 0 ? m / kPowers[-exponent] : m * kPowers[exponent];
    // The 64-bit significand is the first 8 bytes (explicit leading bit); a double keeps its
    // top 53 bits, and the low 11 are 0x400 exactly on a midpoint. Normal doubles only:
    // 10^19 x 10^+-27 stays far from the subnormals and from overflow.
    std::uint64_t significand;
    std::memcpy(&significand, &x, 8);
    if ((significand & 0x7FF) == 0x400) return false;
    v = static_cast<double>(x);
    return true;
  }
#endif
  return false;
}

// The digits of [first, last) after the first nonzero one (the decimal point skipped).
inline int significant_digits(const char* first, const char* last) {
  while (first < last && (*first == '0' || *first == '.')) ++first;
  int n = 0;
  for (; first < last; ++first) n += *first != '.';
  return n;
}

// The field starting at p (ending at a blank or last) when its digits make a mantissa of at
// most 19 significant digits that scale_exactly() converts: returns the field's end with v
// set, nullptr when the field needs the general conversion (or is not a number at all).
[[gnu::always_inline]] inline const char* parse_short_decimal(const char* p, const char* last, double& v) {
  // Branches on what varies from number to number (the sign of a velocity, the zeros of
  // "0.0198") are mispredicted half the time, ~15 cycles each: the sign is taken without one,
  // and leading zeros go into the mantissa as zeros (counted apart only past 19 digits).
  if (p == last) return nullptr;
  const bool negative = *p == '-';
  p += static_cast<int>(negative) | static_cast<int>(*p == '+');
  std::uint64_t mantissa = 0;
  const char* digits_start = p;
  p = append_digits(p, last, mantissa);
  const int integer_digits = static_cast<int>(p - digits_start);
  int fraction_digits = 0;
  if (p < last && *p == '.') {
    const char* fraction_start = ++p;
    p = append_digits(p, last, mantissa);
    fraction_digits = static_cast<int>(p - fraction_start);
  }
  const int digits = integer_digits + fraction_digits;
  // Past 19 digits the mantissa wrapped, unless the extra ones were leading zeros.
  if (digits == 0 || (digits > 19 && significant_digits(digits_start, p) > 19)) return nullptr;
  int exponent = -fraction_digits;
  if (p < last && (*p == 'e' || *p == 'E')) {
    ++p;
    bool negative_exponent = false;
    if (p < last && (*p == '-' || *p == '+')) negative_exponent = *p++ == '-';
    if (p == last || static_cast<unsigned>(*p - '0') >= 10) return nullptr;
    int e = 0;
    for (; p < last && static_cast<unsigned>(*p - '0') < 10; ++p) {
      if (e > 10000) return nullptr;
      e = e * 10 + (*p - '0');
    }
    exponent += negative_exponent ? -e : e;
  }
  if (p != last && !is_blank(*p)) return nullptr;
  double m;
  if (!scale_exactly(mantissa, exponent, m)) return nullptr;
  v = std::bit_cast<double>(std::bit_cast<std::uint64_t>(m) | std::uint64_t{negative} << 63);  // m >= +0
  return p;
}

}  // namespace decimal

// The general conversion (std::from_chars) of the field at p, for what the fast path leaves.
const char* parse_real_field_general(const char* p, const char* last, double& v);

// Parses the whitespace-delimited field that starts at p (no leading blanks) and ends at a
// space, a tab or last, in one pass; returns the end of the field, or nullptr when the field
// is not a number. Same result as parse_real on the field.
inline const char* parse_real_field(const char* p, const char* last, double& v) {
  if (const char* end = decimal::parse_short_decimal(p, last, v)) return end;
  return parse_real_field_general(p, last, v);
}

// The same for an integer field (std::from_chars, inline here for the same reason).
inline const char* parse_int_field(const char* p, const char* last, std::int64_t& v) {
  const char* s = p < last && *p == '+' ? p + 1 : p;
  const auto r = std::from_chars(s, last, v);
  if (r.ec != std::errc() || r.ptr == s || (r.ptr != last && !decimal::is_blank(*r.ptr))) return nullptr;
  return r.ptr;
}

}  // namespace kin
