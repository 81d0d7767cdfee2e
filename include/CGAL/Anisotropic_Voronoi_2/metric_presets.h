// The metric fields a command-line tool can name with `--metric SPEC`: the analytic fields of
// shared/data/metrics.md (M1 to M5) and background meshes.
#ifndef CGAL_ANISOTROPIC_VORONOI_2_METRIC_PRESETS_H
#define CGAL_ANISOTROPIC_VORONOI_2_METRIC_PRESETS_H

#include <CGAL/Anisotropic_metric_2.h>
#include <CGAL/Anisotropic_metric_field_2.h>
#include <CGAL/Anisotropic_Voronoi_2/Background_mesh_metric_field_2.h>
#include <CGAL/Anisotropic_Voronoi_2/IO/read_sites.h>
#include <CGAL/Anisotropic_Voronoi_2/exceptions.h>
#include <CGAL/Gmpq.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <boost/optional.hpp>

namespace CGAL {
namespace Anisotropic_Voronoi_2 {
namespace internal {
namespace metric_presets {

[[noreturn]] inline void fail(const std::string& spec, const std::string& what) {
  throw Error("metric '" + spec + "': " + what);
}

// The exact value of a decimal parameter.
inline Gmpq exact_parameter(const std::string& spec, const std::string& name,
                            const std::string& text) {
  const boost::optional<Gmpq> q = IO::parse_decimal(text);
  if (!q) fail(spec, "bad number '" + text + "' for " + name);
  return *q;
}

// A positive parameter, exactly.
inline Gmpq positive_exact_parameter(const std::string& spec, const std::string& name,
                                     const std::string& text) {
  const Gmpq q = exact_parameter(spec, name, text);
  const double d = CGAL::to_double(q);
  if (!(q > 0) || !(d > 0) || !std::isfinite(d))
    fail(spec, name + " must be a positive number in the range of double, found " + text);
  return q;
}

// A positive parameter in double (the analytic fields are evaluated in double).
inline double positive_parameter(const std::string& spec, const std::string& name,
                                 const std::string& text) {
  return CGAL::to_double(positive_exact_parameter(spec, name, text));
}

inline std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> r;
  std::size_t begin = 0;
  for (std::size_t end; (end = s.find(sep, begin)) != std::string::npos; begin = end + 1)
    r.push_back(s.substr(begin, end - begin));
  r.push_back(s.substr(begin));
  return r;
}

// Overrides the named parameters from `KEY=VALUE,KEY=VALUE`; each keeps its default otherwise.
inline void keyword_parameters(const std::string& spec, const std::string& preset,
                               const std::string& args,
                               const std::vector<std::pair<std::string, double*>>& parameters) {
  std::string names;
  for (const auto& p : parameters) names += (names.empty() ? "" : ", ") + p.first;
  std::vector<std::string> seen;
  for (const std::string& item : split(args, ',')) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos)
      fail(spec, "expected KEY=VALUE, found '" + item + "' (" + preset + " takes " + names + ")");
    const std::string key = item.substr(0, eq);
    bool known = false;
    for (const auto& p : parameters)
      if (p.first == key) {
        known = true;
        *p.second = positive_parameter(spec, key, item.substr(eq + 1));
      }
    if (!known) fail(spec, "unknown parameter '" + key + "' (" + preset + " takes " + names + ")");
    for (const std::string& k : seen)
      if (k == key) fail(spec, "parameter '" + key + "' given twice");
    seen.push_back(key);
  }
}

// h0 + 2 (0.1 - h0) |t - 0.5|: the layer size of metrics.md M2 to M4.
inline double layer_size(double h0, double t) { return h0 + 2 * (0.1 - h0) * std::abs(t - 0.5); }

// M2 (linear): diag(1/hx^2, 1/hy^2).
inline std::array<double, 3> linear(double y, double h0, double hx) {
  const double hy = layer_size(h0, y);
  return {1 / (hx * hx), 0.0, 1 / (hy * hy)};
}

// M3/M4 (polar1, polar2): R(t) diag(1/hr^2, 1/ht^2) R(t)^T in the component form of metrics.md.
inline std::array<double, 3> polar(double x, double y, double hr, double ht) {
  const double r2 = x * x + y * y, ir = 1 / (hr * hr), it = 1 / (ht * ht);
  return {(x * x * ir + y * y * it) / r2, x * y * (ir - it) / r2, (y * y * ir + x * x * it) / r2};
}

inline std::array<double, 3> polar1(double x, double y, double h0, double ht) {
  return polar(x, y, layer_size(h0, std::sqrt(x * x + y * y)), ht);
}

inline std::array<double, 3> polar2(double x, double y, double h0) {
  const double r = std::sqrt(x * x + y * y), d = 10 * (0.6 - r);
  return polar(x, y, layer_size(h0, r), d < 0 ? 0.1 : d / 40 + (1 - d) * 0.1);
}

// M5 (hypshock): (1/h^2) (I + (1 - 1/|g|^2) g g^T), g the gradient of the tanh layer.
inline std::array<double, 3> hypshock(double x, double y, double delta, double h) {
  const double t = std::tanh((2 * x - std::sin(5 * y)) / delta);
  const double s = (1 - t * t) / delta;
  const double g1 = 2 * s + 3 * x * x + y * y, g2 = -5 * s * std::cos(5 * y) + 2 * x * y;
  const double k = 1 - 1 / (g1 * g1 + g2 * g2), ih2 = 1 / (h * h);
  return {ih2 * (1 + k * g1 * g1), ih2 * k * g1 * g2, ih2 * (1 + k * g2 * g2)};
}

} // namespace metric_presets
} // namespace internal

/*!
 * \ingroup PkgAnisotropicVoronoi2Ref
 * The metric field named by `spec`, the argument of a command-line option `--metric SPEC`.
 * `spec` is a preset name, optionally followed by `:` and parameters:
 *
 * - `identity`: the Euclidean metric.
 * - `const:H1,H2,THETA_DEG` (M1 of `shared/data/metrics.md`): the constant metric
 *   \f$ R(\theta)\,\mathrm{diag}(1/h_1^2, 1/h_2^2)\,R(\theta)^T \f$, size \f$ h_1 \f$ along
 *   \f$ (\cos\theta, \sin\theta) \f$ and \f$ h_2 \f$ across. It is computed exactly from the
 *   decimals \f$ h_1, h_2 \f$ and the doubles \f$ c = \cos\theta \f$, \f$ s = \sin\theta \f$,
 *   hence positive definite for any aspect ratio (\f$ \det M = (c^2+s^2)^2/(h_1^2 h_2^2) \f$).
 * - `linear[:h0=H0,hx=HX]` (M2, UGAWG linear): \f$ \mathrm{diag}(1/h_x^2, 1/h_y^2) \f$ with
 *   \f$ h_y = h_0 + 2(0.1-h_0)|y-0.5| \f$; by default \f$ h_0 = 0.001 \f$, \f$ h_x = 0.1 \f$.
 * - `polar1[:h0=H0,ht=HT]` (M3, UGAWG polar-1): radial size
 *   \f$ h_r = h_0 + 2(0.1-h_0)|r-0.5| \f$, tangential size \f$ h_t \f$; by default
 *   \f$ h_0 = 0.001 \f$, \f$ h_t = 0.1 \f$.
 * - `polar2[:h0=H0]` (M4, UGAWG polar-2): \f$ h_r \f$ as in polar1, \f$ h_t = 0.1 \f$ where
 *   \f$ d = 10(0.6-r) < 0 \f$ and \f$ d/40 + 0.1(1-d) \f$ otherwise.
 * - `hypshock[:delta=DELTA,h=H]` (M5): the gradient metric
 *   \f$ h^{-2}(I + (1 - |g|^{-2})\,g g^T) \f$ of
 *   \f$ \tanh((2x - \sin 5y)/\delta) + x^3 + xy^2 \f$; by default \f$ \delta = 0.6 \f$,
 *   \f$ h = 0.1 \f$.
 * - `file:BASENAME`: the background mesh of `IO::read_background_mesh()`.
 *
 * Parameters are decimal numbers and must be positive (`THETA_DEG` may be any number).
 * The analytic fields M2 to M5 are `CGAL::Function_metric_field_2` models, evaluated in double
 * at the double nearest the point and converted exactly; polar1 and polar2 are undefined at the
 * origin and throw `CGAL::Anisotropic_Voronoi_2::Invalid_metric_error` there. The field is
 * named `spec` (for background meshes, `BASENAME`).
 *
 * An unknown preset, a malformed or unknown parameter, or a wrong number of parameters throws
 * `CGAL::Anisotropic_Voronoi_2::Error` with the message `metric 'SPEC': problem`; a background
 * mesh that cannot be read throws what `IO::read_background_mesh()` throws.
 */
template <class K>
Any_metric_field_2<K> make_metric_field(const std::string& spec) {
  namespace P = internal::metric_presets;
  typedef Anisotropic_metric_2<K> Metric_2;
  typedef typename K::FT FT;
  typedef std::array<double, 3> Entries;
  const std::size_t colon = spec.find(':');
  const std::string preset = spec.substr(0, colon);
  const bool has_args = colon != std::string::npos;
  const std::string args = has_args ? spec.substr(colon + 1) : std::string();
  const auto function = [&](std::function<Entries(double, double)> f) {
    return Any_metric_field_2<K>(Function_metric_field_2<K>(std::move(f), spec));
  };
  const auto keywords = [&](const std::vector<std::pair<std::string, double*>>& parameters) {
    if (has_args) P::keyword_parameters(spec, preset, args, parameters);
  };

  if (preset == "identity") {
    if (has_args) P::fail(spec, "identity takes no parameters");
    return Constant_metric_field_2<K>(Metric_2(), spec);
  }
  if (preset == "const") {
    const std::vector<std::string> v = has_args ? P::split(args, ',') : std::vector<std::string>();
    if (v.size() != 3)
      P::fail(spec, "const needs 3 parameters H1,H2,THETA_DEG, found " + std::to_string(v.size()));
    const FT h1(P::positive_exact_parameter(spec, "H1", v[0])),
        h2(P::positive_exact_parameter(spec, "H2", v[1]));
    const double theta = CGAL::to_double(P::exact_parameter(spec, "THETA_DEG", v[2]));
    if (!std::isfinite(theta)) P::fail(spec, "THETA_DEG out of the range of double: " + v[2]);
    const double radians = theta * (3.14159265358979323846 / 180);
    const FT c(std::cos(radians)), s(std::sin(radians));
    const FT i1 = 1 / (h1 * h1), i2 = 1 / (h2 * h2);
    return Constant_metric_field_2<K>(
        Metric_2(c * c * i1 + s * s * i2, s * c * (i1 - i2), s * s * i1 + c * c * i2,
                 "metric '" + spec + "'"),
        spec);
  }
  if (preset == "linear") {
    double h0 = 0.001, hx = 0.1;
    keywords({{"h0", &h0}, {"hx", &hx}});
    return function([=](double, double y) { return P::linear(y, h0, hx); });
  }
  if (preset == "polar1") {
    double h0 = 0.001, ht = 0.1;
    keywords({{"h0", &h0}, {"ht", &ht}});
    return function([=](double x, double y) { return P::polar1(x, y, h0, ht); });
  }
  if (preset == "polar2") {
    double h0 = 0.001;
    keywords({{"h0", &h0}});
    return function([=](double x, double y) { return P::polar2(x, y, h0); });
  }
  if (preset == "hypshock") {
    double delta = 0.6, h = 0.1;
    keywords({{"delta", &delta}, {"h", &h}});
    return function([=](double x, double y) { return P::hypshock(x, y, delta, h); });
  }
  if (preset == "file") {
    if (args.empty()) P::fail(spec, "file needs a BASENAME (file:BASENAME)");
    return IO::read_background_mesh<K>(args);
  }
  P::fail(spec, "unknown preset '" + preset + "' (" +
                    "identity, const, linear, polar1, polar2, hypshock, file)");
}

/// A short description of the presets of `make_metric_field()`, for a `--help` text.
inline std::string metric_presets_help() {
  return "  identity                   Euclidean metric\n"
         "  const:H1,H2,THETA_DEG      constant: size H1 along angle THETA_DEG, H2 across\n"
         "  linear[:h0=0.001,hx=0.1]   UGAWG linear: diag(1/hx^2, 1/hy^2),\n"
         "                             hy = h0 + 2 (0.1 - h0) |y - 0.5|\n"
         "  polar1[:h0=0.001,ht=0.1]   UGAWG polar-1: radial size h0 + 2 (0.1 - h0) |r - 0.5|,\n"
         "                             tangential size ht (undefined at the origin)\n"
         "  polar2[:h0=0.001]          UGAWG polar-2: polar-1 refined tangentially near r = 0.5\n"
         "  hypshock[:delta=0.6,h=0.1] gradient metric of tanh((2x - sin 5y)/delta) + x^3 + x y^2\n"
         "  file:BASENAME              background mesh BASENAME.node/.ele/.mtr, metric\n"
         "                             interpolated linearly (.mtr: '#vertices 3', then\n"
         "                             'm11 m12 m22' per vertex)\n";
}

} // namespace Anisotropic_Voronoi_2
} // namespace CGAL

#endif
