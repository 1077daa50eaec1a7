#include "kin/number_format.hpp"

#include <fmt/format.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <system_error>

namespace kin {

namespace {

using decimal::kExactPowers;

constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

constexpr auto kPowersOfTen = [] {
  std::array<std::uint64_t, 20> p{};
  p[0] = 1;
  for (std::size_t k = 1; k < p.size(); ++k) p[k] = 10 * p[k - 1];
  return p;
}();

// The number of decimal digits of m > 0: log10(2) ~ 1233/4096 gives it from the bit length,
// up to one, which a comparison settles.
int decimal_length(std::uint64_t m) {
  const int guess = ((64 - std::countl_zero(m)) * 1233) >> 12;
  return guess + (m >= kPowersOfTen[static_cast<std::size_t>(guess)] ? 1 : 0);
}

// The text is assembled in registers and stored in 16-byte pieces at its final place: small
// stores read back by wide loads (a scratch buffer, memmove) stall store forwarding, and that
// cost more than finding the digits.
__extension__ using Chars16 = unsigned __int128;  // 16 chars, the first in the lowest byte
static_assert(std::endian::native == std::endian::little, "the digits are laid out for a little-endian store");

// The eight digits of x < 10^8 as ASCII, the first in the lowest byte: x is split into halves
// of four digits, then of two, then one, in lanes of one word (x * 10486 >> 20 is x / 100 for
// x < 10^4, x * 103 >> 10 is x / 10 for x < 100).
std::uint64_t eight_digits(std::uint32_t x) {
  std::uint64_t t = (x / 10000) | (static_cast<std::uint64_t>(x % 10000) << 32);
  std::uint64_t high = ((t * 10486) >> 20) & 0x0000007F0000007FULL;
  t = high | ((t - high * 100) << 16);
  high = ((t * 103) >> 10) & 0x000F000F000F000FULL;
  t = high | ((t - high * 10) << 8);
  return t + 0x3030303030303030ULL;
}

// The sixteen digits of m < 10^16, zero-padded.
Chars16 sixteen_digits(std::uint64_t m) {
  return eight_digits(static_cast<std::uint32_t>(m / 100000000)) |
         (static_cast<Chars16>(eight_digits(static_cast<std::uint32_t>(m % 100000000))) << 64);
}

// Stores 16 bytes at p (the chars that count, then scratch) and returns p + count.
char* put(char* p, Chars16 chars, int count) {
  std::memcpy(p, &chars, sizeof chars);
  return p + count;
}

// Writes the digits of a plain number with `integer` digits before the point (0 < integer <
// count <= 16), from `digits`, which holds count digits from its lowest byte.
char* put_with_point(char* p, Chars16 digits, int count, int integer) {
  const Chars16 low = (static_cast<Chars16>(1) << (8 * integer)) - 1;
  const Chars16 text = (digits & low) | ((digits & ~low) << 8) | (static_cast<Chars16>('.') << (8 * integer));
  if (count < 16) return put(p, text, count + 1);
  put(p, text, 16);  // the last digit was shifted out
  p[16] = static_cast<char>(digits >> 120);
  return p + 17;
}

// The shortest digits of v when it has at most eight significant ones (what "%g" and most
// dumps hold), in a fraction of Dragonbox's time: m = round(|v| 10^(7-x)), x the decimal
// exponent, is the only candidate of eight digits (the values that read back as v span far
// less than 1 there), and one correctly rounded division checks that it reads back as v;
// any shorter form of v is m without its trailing zeros. False when v has more digits, or
// when |v| is outside [1e-15, 1e8), where 10^(7-x) is not an exact double.
bool eight_digit_decimal(double v, std::uint64_t& digits, int& count, int& exponent) {
  const double a = std::fabs(v);
  const int e2 = static_cast<int>(std::bit_cast<std::uint64_t>(a) >> 52) - 1023;  // 2^e2 <= a < 2^(e2+1)
  int x = (e2 * 78913) >> 18;  // floor(e2 log10 2): 10^x <= a < 2 10^(x+1)
  if (x < -15 || x > 7) return false;
  double scaled = a * kExactPowers[7 - x];
  if (scaled >= 1e8) {
    if (++x > 7) return false;
    scaled = a * kExactPowers[7 - x];
  }
  const auto m = static_cast<std::uint64_t>(scaled + 0.5);
  if (m < 10000000 || m >= 100000000 || static_cast<double>(m) / kExactPowers[7 - x] != a) return false;
  digits = eight_digits(static_cast<std::uint32_t>(m));
  const int trailing_zeros = std::countl_zero(digits ^ 0x3030303030303030ULL) / 8;  // '0's at the end
  count = 8 - trailing_zeros;
  exponent = x - 7 + trailing_zeros;
  return true;
}

// The text std::to_chars(out, out + 32, v) writes, in less than half its time: the shortest
// digits (eight_digit_decimal, else fmt's Dragonbox through its detail API: fmt's public
// formatting chooses between plain and exponent notation by another rule), laid out as
// to_chars does: plain or scientific, whichever is shorter, plain on a tie (the C++ standard's
// rule). Finite nonzero v only. Writes up to 32 bytes at out (the text, at most 25 chars, then
// scratch) and returns the text's end.
char* write_shortest(char* out, double v) {
  // The digits: a first one apart when there are 17, the others left-aligned in `rest`.
  int n, e;
  bool has_lead = false;
  char lead = 0;
  Chars16 rest;
  std::uint64_t eight;
  if (eight_digit_decimal(v, eight, n, e)) {
    rest = eight;
  } else {
    const auto decimal = fmt::detail::dragonbox::to_decimal(v);  // v = significand * 10^exponent
    const std::uint64_t m = decimal.significand;
    e = decimal.exponent;
    n = decimal_length(m);  // at most 17
    has_lead = n == 17;
    lead = static_cast<char>('0' + m / 10000000000000000ULL);
    rest = has_lead ? sixteen_digits(m % 10000000000000000ULL) : sixteen_digits(m) >> (8 * (16 - n));
  }
  const int rest_count = has_lead ? 16 : n;
  const int x = n - 1 + e;  // the scientific exponent
  const int sci_length = (n == 1 ? 1 : n + 1) + 2 + (x <= -100 || x >= 100 ? 3 : 2);
  const int plain_length = e >= 0 ? n + e : (n + e > 0 ? n + 1 : 2 - e);
  const bool plain = plain_length <= sci_length;
  if (plain && e > 0) {
    // Plain digits past the shortest ones cost no length, so to_chars writes the exact
    // integer (58393917411621872, not ...870): leave those to it.
    return std::to_chars(out, out + 32, v).ptr;
  }
  char* p = out;
  if (v < 0) *p++ = '-';
  // Digits contiguous from p.
  auto put_all = [&](char* q) {
    if (has_lead) *q++ = lead;
    return put(q, rest, rest_count);
  };
  if (plain) {
    if (e == 0) return put_all(p);
    const int integer = n + e;
    if (integer <= 0) {  // 0.000ddd: plain is no longer than scientific only with at most 3 zeros
      std::memcpy(p, "0.000000", 8);
      return put_all(p + 2 - integer);
    }
    if (!has_lead) return put_with_point(p, rest, n, integer);
    *p++ = lead;
    if (integer == 1) {
      *p++ = '.';
      return put(p, rest, 16);
    }
    return put_with_point(p, rest, 16, integer - 1);
  }
  if (has_lead) {
    p[0] = lead;
    p[1] = '.';
    p = put(p + 2, rest, 16);
  } else {
    p[0] = static_cast<char>(rest);
    p[1] = '.';
    p = n == 1 ? p + 1 : put(p + 2, rest >> 8, n - 1);
  }
  *p++ = 'e';
  *p++ = x < 0 ? '-' : '+';
  int a = x < 0 ? -x : x;
  if (a >= 100) {
    *p++ = static_cast<char>('0' + a / 100);
    a %= 100;
  }
  *p++ = kDigitPairs[a * 2];
  *p++ = kDigitPairs[a * 2 + 1];
  return p;
}

}  // namespace

char* write_number(char* out, double v) {
  if (std::isnan(v)) v = std::numeric_limits<double>::quiet_NaN();  // "nan", never "-nan"
  return std::isfinite(v) && v != 0.0 ? write_shortest(out, v) : std::to_chars(out, out + 32, v).ptr;
}

void append_number(std::string& out, double v) {
  // Written in place at the end of out (a copy through a buffer costs a third of the time).
  const std::size_t old_size = out.size();
  out.resize(old_size + 32);
  char* end = write_number(out.data() + old_size, v);
  out.resize(static_cast<std::size_t>(end - out.data()));
}

void append_number(std::string& out, std::int64_t v) {
  std::array<char, 24> buf;
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out.append(buf.data(), r.ptr);
}

std::string format_number(double v) {
  std::string s;
  append_number(s, v);
  return s;
}

namespace {

using decimal::is_blank;

bool from_chars_whole(const char* first, const char* last, double& v) {
  const char* s = *first == '+' ? first + 1 : first;  // from_chars refuses a leading '+'
  if (s == last) return false;
  const auto r = std::from_chars(s, last, v);
  // Out of range (1e999) is refused along with garbage: a silent infinity would be a wrong number.
  return r.ec == std::errc() && r.ptr == last;
}

}  // namespace

bool parse_real(const char* first, const char* last, double& v) {
  if (first == last) return false;
  if (decimal::parse_short_decimal(first, last, v) == last) return true;
  return from_chars_whole(first, last, v);
}

const char* parse_real_field_general(const char* p, const char* last, double& v) {
  const char* end = p;
  while (end < last && !is_blank(*end)) ++end;
  if (end == p) return nullptr;
  return from_chars_whole(p, end, v) ? end : nullptr;
}

std::optional<double> parse_double(std::string_view s) {
  double v = 0.0;
  if (!parse_real(s.data(), s.data() + s.size(), v)) return std::nullopt;
  return v;
}

std::optional<std::int64_t> parse_int(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  std::int64_t v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

std::string join(const std::vector<std::string>& items, char separator) {
  std::string out;
  for (const auto& item : items) {
    if (!out.empty()) out += separator;
    out += item;
  }
  return out;
}

std::string join(const std::vector<double>& numbers, char separator) {
  std::vector<std::string> items;
  for (const double v : numbers) items.push_back(format_number(v));
  return join(items, separator);
}

std::string readable(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace kin
