#include "kin/number_format.hpp"

#include <array>
#include <system_error>

namespace kin {

void append_number(std::string& out, double v) {
  std::array<char, 32> buf;
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out.append(buf.data(), r.ptr);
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

// Powers of ten that are exact doubles.
constexpr double kExactPowers[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                     1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

bool is_blank(char c) { return c == ' ' || c == '\t'; }

// Clinger's fast path over the field starting at p (ending at a blank or last): returns the
// field's end with v set when the decimal's digits make a mantissa below 2^53 and its power of
// ten is within 10^+-22, so that one multiplication or division rounds correctly; nullptr when
// the field needs the general conversion (or is not a number at all).
const char* parse_short_decimal(const char* p, const char* last, double& v) {
  bool negative = false;
  if (p < last && (*p == '-' || *p == '+')) negative = *p++ == '-';
  // Every digit goes into the mantissa (leading zeros too): at most 19 fit a uint64_t, and
  // the fast path needs the mantissa below 2^53 in the end.
  std::uint64_t mantissa = 0;
  const char* digits_start = p;
  while (p < last && static_cast<unsigned>(*p - '0') < 10) mantissa = mantissa * 10 + static_cast<unsigned>(*p++ - '0');
  int integer_digits = static_cast<int>(p - digits_start);
  int fraction_digits = 0;
  if (p < last && *p == '.') {
    const char* fraction_start = ++p;
    while (p < last && static_cast<unsigned>(*p - '0') < 10) mantissa = mantissa * 10 + static_cast<unsigned>(*p++ - '0');
    fraction_digits = static_cast<int>(p - fraction_start);
  }
  if (integer_digits + fraction_digits == 0 || integer_digits + fraction_digits > 19) return nullptr;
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
  if (mantissa > (std::uint64_t{1} << 53)) return nullptr;
  double m = static_cast<double>(mantissa);  // exact below 2^53
  if (mantissa != 0) {
    if (exponent < -22 || exponent > 22) return nullptr;
    m = exponent < 0 ? m / kExactPowers[-exponent] : m * kExactPowers[exponent];
  }
  v = negative ? -m : m;
  return p;
}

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
  if (parse_short_decimal(first, last, v) == last) return true;
  return from_chars_whole(first, last, v);
}

const char* parse_real_field(const char* p, const char* last, double& v) {
  if (const char* end = parse_short_decimal(p, last, v)) return end;
  const char* end = p;
  while (end < last && !is_blank(*end)) ++end;
  if (end == p) return nullptr;
  return from_chars_whole(p, end, v) ? end : nullptr;
}

const char* parse_int_field(const char* p, const char* last, std::int64_t& v) {
  const char* s = p < last && *p == '+' ? p + 1 : p;
  const auto r = std::from_chars(s, last, v);
  if (r.ec != std::errc() || r.ptr == s || (r.ptr != last && !is_blank(*r.ptr))) return nullptr;
  return r.ptr;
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

}  // namespace kin
