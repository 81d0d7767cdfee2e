// Readers for site files (`x y m11 m12 m22` per line) and point files (`x y` per line).
// Numbers are decimal literals converted to exact rationals: "0.1" is 1/10, not the double
// nearest to it.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_IO_READ_SITES_H
#define CGAL_ANISOTROPIC_VORONOI_2_IO_READ_SITES_H

#include <CGAL/Anisotropic_metric_2.h>
#include <CGAL/Anisotropic_Voronoi_2/exceptions.h>
#include <CGAL/Gmpq.h>
#include <CGAL/Gmpz.h>

#include <boost/functional/hash.hpp>
#include <boost/optional.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <istream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace IO {

/// Largest decimal exponent parse_decimal() accepts; beyond it a literal is rejected rather
/// than turned into a rational with thousands of digits.
constexpr long max_decimal_exponent = 9999;

namespace internal {

// r = 10^k; the powers a file's literals use (a few dozen) are kept: computing one took a
// fifth of reading a site file.
inline void power_of_ten(mpz_ptr r, unsigned long k) {
  constexpr unsigned long kept = 64;
  if (k >= kept) return mpz_ui_pow_ui(r, 10, k);
  thread_local std::vector<Gmpz> powers{Gmpz(1)};
  while (powers.size() <= k) powers.push_back(powers.back() * 10);
  mpz_set(r, powers[k].mpz());
}

} // namespace internal

/*!
 * The exact value of a decimal literal `[+-]digits[.digits][(e|E)[+-]digits]` (digits may be
 * missing on one side of the point, not both), or none for anything else: `nan`, `inf`, hex,
 * trailing characters, an exponent beyond max_decimal_exponent.
 */
inline boost::optional<Gmpq> parse_decimal(const std::string& s) {
  std::size_t i = 0;
  const bool negative = i < s.size() && s[i] == '-';
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
  std::string digits; // mantissa without the point
  digits.reserve(s.size());
  std::size_t frac_digits = 0;
  for (; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i) digits += s[i];
  if (i < s.size() && s[i] == '.')
    for (++i; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i, ++frac_digits)
      digits += s[i];
  if (digits.empty()) return boost::none;
  long exponent = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    const bool exp_negative = i < s.size() && s[i] == '-';
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
    if (i == s.size()) return boost::none;
    for (; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])); ++i) {
      exponent = 10 * exponent + (s[i] - '0');
      if (exponent > max_decimal_exponent) return boost::none;
    }
    if (exp_negative) exponent = -exponent;
  }
  if (i != s.size()) return boost::none;
  Gmpq r; // (its own representation, written in place: a site file holds thousands)
  const mpz_ptr num = mpq_numref(r.mpq()), den = mpq_denref(r.mpq());
  mpz_set_str(num, digits.c_str(), 10);
  if (negative) mpz_neg(num, num);
  const long shift = exponent - static_cast<long>(frac_digits);
  internal::power_of_ten(den, static_cast<unsigned long>(shift < 0 ? -shift : shift));
  if (shift < 0) {
    mpq_canonicalize(r.mpq());
  } else { // (den as scratch)
    mpz_mul(num, num, den);
    mpz_set_ui(den, 1);
  }
  return r;
}

namespace internal {

// Splits a line into whitespace-separated fields, dropping everything from '#' on, into r
// (whose strings are reused: a file has thousands of lines).
inline void fields(const std::string& line, std::vector<std::string>& r) {
  auto space = [](char c) { // (isspace() of the C locale, without a call per character)
    return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
  };
  const std::size_t end = (std::min)(line.find('#'), line.size());
  std::size_t n = 0;
  for (std::size_t i = 0; i < end;) {
    while (i < end && space(line[i])) ++i;
    const std::size_t first = i;
    while (i < end && !space(line[i])) ++i;
    if (i == first) break;
    if (n < r.size()) r[n].assign(line, first, i - first);
    else r.emplace_back(line, first, i - first);
    ++n;
  }
  r.resize(n);
}

// A hash of an exact point (canonical rationals: equal points, equal limbs).
struct Point_hash {
  std::size_t operator()(const std::pair<Gmpq, Gmpq>& p) const {
    std::size_t h = 0;
    for (const Gmpq* q : {&p.first, &p.second})
      for (mpz_srcptr z : {mpq_numref(q->mpq()), mpq_denref(q->mpq())}) {
        boost::hash_combine(h, mpz_sgn(z));
        boost::hash_range(h, mpz_limbs_read(z), mpz_limbs_read(z) + mpz_size(z));
      }
    return h;
  }
};

inline Gmpq number(const std::string& field, const std::string& file, std::size_t line) {
  const boost::optional<Gmpq> q = parse_decimal(field);
  if (!q) throw Parse_error(file, line, "bad number '" + field + "'");
  return *q;
}

// Calls f(fields, line number) for each non-blank line; other field counts than `n` are errors.
template <class F>
void for_each_record(std::istream& in, const std::string& file, std::size_t n,
                     const char* layout, F f) {
  std::string text;
  std::vector<std::string> v;
  for (std::size_t line = 1; std::getline(in, text); ++line) {
    fields(text, v);
    if (v.empty()) continue;
    if (v.size() != n)
      throw Parse_error(file, line, "expected " + std::to_string(n) + " fields (" + layout +
                                        "), found " + std::to_string(v.size()));
    f(v, line);
  }
  if (in.bad()) throw Error(file + ": read error");
}

inline std::ifstream open(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw Error(file + ": cannot open (" + std::strerror(errno) + ")");
  return in;
}

} // namespace internal

/*!
 * Reads sites, one `x y m11 m12 m22` per line; `#` starts a comment and blank lines are
 * skipped. `file` names the input in error messages. If `lines` is given, it receives the
 * 1-based line of each site. Throws Parse_error ("file:line: problem") for a wrong number of
 * fields, a bad number, a metric that is not positive definite, or a site at the same point as
 * an earlier one.
 */
template <class K>
std::vector<Anisotropic_site_2<K>> read_sites(std::istream& in, const std::string& file,
                                              std::vector<std::size_t>* lines = nullptr) {
  typedef typename K::FT FT;
  std::vector<Anisotropic_site_2<K>> sites;
  std::unordered_map<std::pair<Gmpq, Gmpq>, std::size_t, internal::Point_hash> seen; // -> line
  internal::for_each_record(in, file, 5, "x y m11 m12 m22",
                            [&](const std::vector<std::string>& v, std::size_t line) {
    Gmpq q[5];
    for (int i = 0; i < 5; ++i) q[i] = internal::number(v[i], file, line);
    const auto ins = seen.emplace(std::make_pair(q[0], q[1]), line);
    if (!ins.second)
      throw Parse_error(file, line, "duplicate site: same point as the site on line " +
                                        std::to_string(ins.first->second));
    try {
      sites.emplace_back(typename K::Point_2(FT(q[0]), FT(q[1])),
                         Anisotropic_metric_2<K>(FT(q[2]), FT(q[3]), FT(q[4])));
    } catch (const Invalid_metric_error& e) {
      throw Parse_error(file, line, e.what());
    }
    if (lines) lines->push_back(line);
  });
  return sites;
}

/// Reads the site file `file` (see above); throws Error if it cannot be opened.
template <class K>
std::vector<Anisotropic_site_2<K>> read_sites(const std::string& file,
                                              std::vector<std::size_t>* lines = nullptr) {
  std::ifstream in = internal::open(file);
  return read_sites<K>(in, file, lines);
}

/// Reads points, one `x y` per line, with the comment rules of read_sites().
template <class K>
std::vector<typename K::Point_2> read_points(std::istream& in, const std::string& file,
                                             std::vector<std::size_t>* lines = nullptr) {
  typedef typename K::FT FT;
  std::vector<typename K::Point_2> points;
  internal::for_each_record(in, file, 2, "x y",
                            [&](const std::vector<std::string>& v, std::size_t line) {
    points.emplace_back(FT(internal::number(v[0], file, line)),
                        FT(internal::number(v[1], file, line)));
    if (lines) lines->push_back(line);
  });
  return points;
}

/// Reads the point file `file`; throws Error if it cannot be opened.
template <class K>
std::vector<typename K::Point_2> read_points(const std::string& file,
                                             std::vector<std::size_t>* lines = nullptr) {
  std::ifstream in = internal::open(file);
  return read_points<K>(in, file, lines);
}

} // namespace IO
} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
