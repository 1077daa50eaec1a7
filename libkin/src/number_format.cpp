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

// Clinger's fast path: true with v set when the decimal has a mantissa below 2^53 and a
// power of ten within 10^+-22, so that one multiplication or division rounds correctly.
bool parse_short_decimal(const char* p, const char* last, double& v) {
  bool negative = false;
  if (p < last && (*p == '-' || *p == '+')) negative = *p++ == '-';
  std::uint64_t mantissa = 0;
  int digits = 0;       // significant digits taken into the mantissa
  int exponent = 0;     // decimal exponent of the mantissa's last digit
  bool any = false;
  for (; p < last && *p >= '0' && *p <= '9'; ++p) {
    any = true;
    if (mantissa == 0 && *p == '0') continue;  // leading zeros are not significant
    if (++digits > 15) return false;
    mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
  }
  if (p < last && *p == '.') {
    for (++p; p < last && *p >= '0' && *p <= '9'; ++p) {
      any = true;
      --exponent;
      if (mantissa == 0 && *p == '0') continue;
      if (++digits > 15) return false;
      mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
    }
  }
  if (!any) return false;
  if (p < last && (*p == 'e' || *p == 'E')) {
    ++p;
    bool negative_exponent = false;
    if (p < last && (*p == '-' || *p == '+')) negative_exponent = *p++ == '-';
    if (p == last) return false;
    int e = 0;
    for (; p < last && *p >= '0' && *p <= '9'; ++p) {
      if (e > 10000) return false;
      e = e * 10 + (*p - '0');
    }
    exponent += negative_exponent ? -e : e;
  }
  if (p != last) return false;
  double m = static_cast<double>(mantissa);  // exact: at most 15 digits
  if (mantissa == 0) {
    m = 0.0;
  } else if (exponent < -22 || exponent > 22) {
    return false;
  } else {
    m = exponent < 0 ? m / kExactPowers[-exponent] : m * kExactPowers[exponent];
  }
  v = negative ? -m : m;
  return true;
}

}  // namespace

bool parse_real(const char* first, const char* last, double& v) {
  if (first == last) return false;
  if (parse_short_decimal(first, last, v)) return true;
  const char* s = *first == '+' ? first + 1 : first;  // from_chars refuses a leading '+'
  if (s == last) return false;
  const auto r = std::from_chars(s, last, v);
  // Out of range (1e999) is refused along with garbage: a silent infinity would be a wrong number.
  return r.ec == std::errc() && r.ptr == last;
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
