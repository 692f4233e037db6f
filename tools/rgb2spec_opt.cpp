// rgb2spec_opt: fits the coefficient table of Jakob & Hanika 2019, "A Low-Dimensional Function
// Space for Efficient Spectral Upsampling" (Computer Graphics Forum 38(2)), for linear sRGB.
//
// A reflectance is s(λ) = S(c0 λ² + c1 λ + c2) with S(x) = ½ + x / (2√(1 + x²)). For every cell
// of a res³ grid and every choice of the largest RGB component (three tables, as in the paper),
// we fit (c0, c1, c2) so that the colour of s under illuminant D65, seen by the CIE 1931 2°
// observer and converted to linear sRGB, equals the cell's RGB; the error is CIE76 ΔE in CIELAB
// (the paper's objective). The 3×3 problem is solved by Levenberg–Marquardt with an analytic
// Jacobian, and every cell starts from the solution of an already solved neighbour (the paper's
// continuation), beginning at the grey diagonal, where the solution is known in closed form.
//
// Grid (as in the paper): for table i (the index of the largest component m = rgb[i]),
//   rgb[i] = z,  rgb[(i+1)%3] = x·z,  rgb[(i+2)%3] = y·z,
// with x, y uniform on [0, 1] and z = smoothstep(smoothstep(k / (res−1))), so that the nodes are
// dense near black and near full brightness, where the sigmoid saturates and the coefficients
// change fastest.
//
// Output file (host byte order, little-endian on our targets; read by
// core/src/color/rgb_to_spectrum.cpp):
//   char[8]  magic "SPRGB2S\0"
//   uint32   format version (1)
//   uint32   res
//   float    z[res]                           the z nodes
//   float    coeffs[3][res][res][res][3]      [table i][z index][y index][x index][c0, c1, c2]
// The coefficients are for λ in nm (they are fitted in a normalised wavelength for conditioning
// and converted at the end, in double precision).
//
// Usage: rgb2spec_opt CMF_CSV D65_CSV OUTPUT [--res N] [--threads N]
#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace {

constexpr char kMagic[8] = {'S', 'P', 'R', 'G', 'B', '2', 'S', '\0'};
constexpr std::uint32_t kFormatVersion = 1;

constexpr double kLambdaMinNm = 360.0;
constexpr double kLambdaMaxNm = 830.0;
// The fit uses t = (λ − centre) / half-width ∈ [−1, 1]: with λ in nm the normal equations would
// mix terms of order 1 and 830⁴ and lose most of double's precision.
constexpr double kLambdaCentreNm = 0.5 * (kLambdaMinNm + kLambdaMaxNm);
constexpr double kLambdaHalfWidthNm = 0.5 * (kLambdaMaxNm - kLambdaMinNm);

using Vec3d = std::array<double, 3>;
using Mat3d = std::array<Vec3d, 3>;

// ---- Input tables -------------------------------------------------------------------------------

struct Csv {
  std::vector<std::vector<double>> rows;
};

// Numeric CSV: '#' lines are comments, the first other line is the header.
Csv read_csv(const std::string& path, std::size_t expected_columns) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  Csv csv;
  std::string line;
  bool header_seen = false;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {
      header_seen = true;
      continue;
    }
    std::vector<double> row;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, ',')) {
      char* end = nullptr;
      const double v = std::strtod(field.c_str(), &end);
      if (field.empty() || end == field.c_str() || *end != '\0' || !std::isfinite(v))
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": '" + field +
                                 "' is not a finite number");
      row.push_back(v);
    }
    if (row.size() != expected_columns)
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": expected " +
                               std::to_string(expected_columns) + " fields, found " +
                               std::to_string(row.size()));
    if (!csv.rows.empty() && !(row[0] > csv.rows.back()[0]))
      throw std::runtime_error(path + ":" + std::to_string(line_no) +
                               ": wavelengths must increase strictly");
    csv.rows.push_back(std::move(row));
  }
  if (csv.rows.size() < 2) throw std::runtime_error(path + ": fewer than two data rows");
  return csv;
}

// Colour-matching functions at 1 nm from 360 to 830 nm, and D65 resampled onto the same nodes.
// Colour of a reflectance s: XYZ = Σ_k w_k s(λ_k), w_k = cmf(λ_k) D65(λ_k) / Σ_k ȳ(λ_k) D65(λ_k)
// (1 nm rectangle rule, the same rule as the library's film and the tests). Stored as separate
// arrays padded with zero weights to a multiple of kLanes nodes, so that the fit's inner loop
// runs on independent lanes the compiler can vectorise without reassociating sums.
constexpr int kLanes = 4;
struct Observer {
  std::vector<double> t;           // normalised wavelength of each node
  std::vector<double> wx, wy, wz;  // w_k
  Vec3d white{};                   // Σ_k w_k: XYZ of the perfect reflector, Y = 1
};

Observer load_observer(const std::string& cmf_path, const std::string& d65_path) {
  const Csv cmf = read_csv(cmf_path, 4);
  const Csv d65 = read_csv(d65_path, 2);
  const int n = int(std::lround(kLambdaMaxNm - kLambdaMinNm)) + 1;
  if (int(cmf.rows.size()) != n)
    throw std::runtime_error(cmf_path + ": expected " + std::to_string(n) +
                             " rows (360..830 nm at 1 nm), found " +
                             std::to_string(cmf.rows.size()));
  for (int k = 0; k < n; ++k)
    if (std::fabs(cmf.rows[k][0] - (kLambdaMinNm + k)) > 1e-9)
      throw std::runtime_error(cmf_path + ": row " + std::to_string(k + 1) +
                               " is not at " + std::to_string(int(kLambdaMinNm) + k) + " nm");

  // D65 is tabulated at 5 nm (CIE practice: interpolate linearly). Our CIE table ends at 780 nm;
  // the last value is held beyond it, as core/src/color/cie.cpp does, so both agree exactly.
  auto d65_at = [&](double lambda_nm) {
    const auto& r = d65.rows;
    if (lambda_nm <= r.front()[0]) return r.front()[1];
    if (lambda_nm >= r.back()[0]) return r.back()[1];
    const auto it =
        std::upper_bound(r.begin(), r.end(), lambda_nm,
                         [](double l, const std::vector<double>& row) { return l < row[0]; });
    const auto& hi = *it;
    const auto& lo = *(it - 1);
    const double f = (lambda_nm - lo[0]) / (hi[0] - lo[0]);
    return lo[1] * (1 - f) + hi[1] * f;
  };

  Observer obs;
  double y_norm = 0;
  for (int k = 0; k < n; ++k) {
    const double lambda_nm = kLambdaMinNm + k;
    const double e = d65_at(lambda_nm);
    obs.t.push_back((lambda_nm - kLambdaCentreNm) / kLambdaHalfWidthNm);
    obs.wx.push_back(cmf.rows[k][1] * e);
    obs.wy.push_back(cmf.rows[k][2] * e);
    obs.wz.push_back(cmf.rows[k][3] * e);
    y_norm += cmf.rows[k][2] * e;
  }
  if (!(y_norm > 0))
    throw std::runtime_error(cmf_path + ", " + d65_path +
                             ": the integral of ybar * D65 is not positive");
  for (int k = 0; k < n; ++k) {
    obs.wx[k] /= y_norm;
    obs.wy[k] /= y_norm;
    obs.wz[k] /= y_norm;
    obs.white[0] += obs.wx[k];
    obs.white[1] += obs.wy[k];
    obs.white[2] += obs.wz[k];
  }
  while (obs.t.size() % kLanes != 0) {
    obs.t.push_back(0);
    obs.wx.push_back(0);
    obs.wy.push_back(0);
    obs.wz.push_back(0);
  }
  return obs;
}

// ---- Colour science -----------------------------------------------------------------------------

// IEC 61966-2-1: XYZ → linear sRGB, the same constants as core/src/color/cie.cpp. The fit targets the
// XYZ that this matrix maps to the cell's RGB, so that the library's film reads the RGB back.
constexpr Mat3d kXyzToSrgb = {{{3.2404542, -1.5371385, -0.4985314},
                               {-0.9692660, 1.8760108, 0.0415560},
                               {0.0556434, -0.2040259, 1.0572252}}};

Vec3d mul(const Mat3d& m, const Vec3d& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
          m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

double det(const Mat3d& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

// Cramer's rule; false when the system is (numerically) singular.
bool solve3(const Mat3d& a, const Vec3d& b, Vec3d& x) {
  const double d = det(a);
  if (!(std::fabs(d) > 1e-300) || !std::isfinite(d)) return false;
  for (int c = 0; c < 3; ++c) {
    Mat3d ac = a;
    for (int r = 0; r < 3; ++r) ac[r][c] = b[r];
    x[c] = det(ac) / d;
  }
  return std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
}

Mat3d inverse(const Mat3d& m) {
  Mat3d inv{};
  for (int c = 0; c < 3; ++c) {
    Vec3d e{};
    e[c] = 1;
    Vec3d col;
    if (!solve3(m, e, col)) throw std::logic_error("singular colour matrix");
    for (int r = 0; r < 3; ++r) inv[r][c] = col[r];
  }
  return inv;
}

// CIE 1976 L*a*b* (CIE 015:2018) and its derivative with respect to XYZ.
struct Lab {
  Vec3d white;
  static constexpr double kDelta = 6.0 / 29.0;

  static double f(double u) {
    return u > kDelta * kDelta * kDelta ? std::cbrt(u) : u / (3 * kDelta * kDelta) + 4.0 / 29.0;
  }
  static double df(double u) {
    return u > kDelta * kDelta * kDelta ? 1.0 / (3 * std::cbrt(u) * std::cbrt(u))
                                        : 1.0 / (3 * kDelta * kDelta);
  }
  Vec3d operator()(const Vec3d& xyz) const {
    const double fx = f(xyz[0] / white[0]), fy = f(xyz[1] / white[1]), fz = f(xyz[2] / white[2]);
    return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
  }
  // ∂(L, a, b) / ∂(X, Y, Z)
  Mat3d jacobian(const Vec3d& xyz) const {
    const double gx = df(xyz[0] / white[0]) / white[0];
    const double gy = df(xyz[1] / white[1]) / white[1];
    const double gz = df(xyz[2] / white[2]) / white[2];
    return {{{0, 116 * gy, 0}, {500 * gx, -500 * gy, 0}, {0, 200 * gy, -200 * gz}}};
  }
};

// ---- The sigmoid polynomial ---------------------------------------------------------------------

// S(x) and S'(x) = ½ (1 + x²)^(−3/2) with q = √(1 + x²), using one division:
//   S'(x) = ½ / q³ and, for x < 0, S(x) = ½ + x/(2q) = ½ / (q (q − x)), whose terms are both
//   positive, so dark colours (x ≪ 0) lose no precision to cancellation; S(x) = 1 − S(−|x|).
// Branch-free so that the integration loop vectorises. Past |x| ≈ 1e77, q⁴ overflows and the
// result is still the right limit (S = 0 or 1, S' = 0); past 1e154 it is NaN. No fitted
// polynomial comes near either; fit_cell rejects a trial step that does.
inline void sigmoid_and_derivative(double x, double& s, double& ds) {
  const double ax = std::fabs(x);
  const double q = std::sqrt(1 + ax * ax);
  const double inv = 0.5 / (q * q * q * (q + ax));
  const double tail = q * q * inv;  // S(−|x|)
  s = 0.5 + std::copysign(0.5 - tail, x);
  ds = (q + ax) * inv;
}

struct Fit {
  Vec3d lab;     // CIELAB of the fitted spectrum
  Mat3d dlab;    // ∂Lab / ∂(A, B, C) for p(t) = A t² + B t + C
};

Fit evaluate(const Observer& obs, const Lab& lab, const Vec3d& coef) {
  // Per-lane partial sums of XYZ (s*) and of ∂XYZ/∂(A, B, C) (a*, b*, c*).
  double sx[kLanes] = {}, sy[kLanes] = {}, sz[kLanes] = {};
  double ax[kLanes] = {}, ay[kLanes] = {}, az[kLanes] = {};
  double bx[kLanes] = {}, by[kLanes] = {}, bz[kLanes] = {};
  double cx[kLanes] = {}, cy[kLanes] = {}, cz[kLanes] = {};
  const std::size_t n = obs.t.size();
  const double* tt = obs.t.data();
  const double* wx = obs.wx.data();
  const double* wy = obs.wy.data();
  const double* wz = obs.wz.data();
  for (std::size_t k = 0; k < n; k += kLanes) {
    for (int l = 0; l < kLanes; ++l) {
      const double t = tt[k + l];
      const double x = (coef[0] * t + coef[1]) * t + coef[2];
      double s, ds;
      sigmoid_and_derivative(x, s, ds);
      const double dst = ds * t, dstt = dst * t;
      sx[l] += wx[k + l] * s;
      sy[l] += wy[k + l] * s;
      sz[l] += wz[k + l] * s;
      ax[l] += wx[k + l] * dstt;
      ay[l] += wy[k + l] * dstt;
      az[l] += wz[k + l] * dstt;
      bx[l] += wx[k + l] * dst;
      by[l] += wy[k + l] * dst;
      bz[l] += wz[k + l] * dst;
      cx[l] += wx[k + l] * ds;
      cy[l] += wy[k + l] * ds;
      cz[l] += wz[k + l] * ds;
    }
  }
  Vec3d xyz{};
  Mat3d dxyz{};  // ∂XYZ / ∂(A, B, C)
  for (int l = 0; l < kLanes; ++l) {
    xyz[0] += sx[l], xyz[1] += sy[l], xyz[2] += sz[l];
    dxyz[0][0] += ax[l], dxyz[1][0] += ay[l], dxyz[2][0] += az[l];
    dxyz[0][1] += bx[l], dxyz[1][1] += by[l], dxyz[2][1] += bz[l];
    dxyz[0][2] += cx[l], dxyz[1][2] += cy[l], dxyz[2][2] += cz[l];
  }
  Fit fit;
  fit.lab = lab(xyz);
  const Mat3d dl = lab.jacobian(xyz);
  for (int r = 0; r < 3; ++r)
    for (int j = 0; j < 3; ++j)
      fit.dlab[r][j] = dl[r][0] * dxyz[0][j] + dl[r][1] * dxyz[1][j] + dl[r][2] * dxyz[2][j];
  return fit;
}

double squared_error(const Vec3d& a, const Vec3d& b) {
  return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
         (a[2] - b[2]) * (a[2] - b[2]);
}

// Levenberg–Marquardt on the residual r(c) = Lab(c) − target (3 equations, 3 unknowns), starting
// at `coef` (or at `fallback` if `coef` does not evaluate to a finite colour), which it
// overwrites. Returns the final ΔE (CIE76).
double fit_cell(const Observer& obs, const Lab& lab, const Vec3d& target_lab,
                const Vec3d& fallback, Vec3d& coef, long& evaluations) {
  constexpr int kMaxIterations = 64;
  constexpr double kTargetDeltaE = 1e-5;
  Fit fit = evaluate(obs, lab, coef);
  ++evaluations;
  double err2 = squared_error(fit.lab, target_lab);
  if (!std::isfinite(err2)) {
    coef = fallback;
    fit = evaluate(obs, lab, coef);
    ++evaluations;
    err2 = squared_error(fit.lab, target_lab);
  }
  double mu = 1e-6;  // damping, relative to the diagonal of JᵀJ
  for (int it = 0; it < kMaxIterations && err2 > kTargetDeltaE * kTargetDeltaE; ++it) {
    Vec3d r, g{};
    for (int i = 0; i < 3; ++i) r[i] = fit.lab[i] - target_lab[i];
    Mat3d jtj{};
    for (int a = 0; a < 3; ++a) {
      for (int i = 0; i < 3; ++i) g[a] += fit.dlab[i][a] * r[i];
      for (int b = 0; b < 3; ++b)
        for (int i = 0; i < 3; ++i) jtj[a][b] += fit.dlab[i][a] * fit.dlab[i][b];
    }
    bool improved = false;
    // Raise the damping until a step lowers the error; a saturated sigmoid makes JᵀJ nearly
    // singular, which the damping regularises.
    for (int tries = 0; tries < 24 && !improved; ++tries) {
      Mat3d a = jtj;
      for (int d = 0; d < 3; ++d) a[d][d] += mu * std::max(jtj[d][d], 1e-12);
      Vec3d step;
      if (solve3(a, {-g[0], -g[1], -g[2]}, step)) {
        const Vec3d trial = {coef[0] + step[0], coef[1] + step[1], coef[2] + step[2]};
        const Fit trial_fit = evaluate(obs, lab, trial);
        ++evaluations;
        const double trial_err2 = squared_error(trial_fit.lab, target_lab);
        if (std::isfinite(trial_err2) && trial_err2 < err2) {
          coef = trial;
          fit = trial_fit;
          err2 = trial_err2;
          mu = std::max(mu * 0.1, 1e-12);
          improved = true;
          break;
        }
      }
      mu *= 10;
    }
    if (!improved) break;  // a local minimum of the error: the colour is not reachable exactly
  }
  return std::sqrt(err2);
}

// ---- The table ----------------------------------------------------------------------------------

double smoothstep(double x) { return x * x * (3 - 2 * x); }

// S⁻¹(v) for v in (0, 1): the constant polynomial of a grey.
double inverse_sigmoid(double v) { return (v - 0.5) / std::sqrt(v * (1 - v)); }

struct Options {
  std::string cmf_path, d65_path, output_path;
  int res = 64;
  int threads = 0;  // 0: hardware concurrency
};

struct Stats {
  double max_delta_e = 0;
  double sum_delta_e = 0;
  long cells = 0;
  long cells_above_1e_3 = 0;
  long evaluations = 0;  // spectrum integrations, the cost of the fit
  long non_finite = 0;   // cells whose fit failed to give finite coefficients (must stay 0)
  void add(double de) {
    max_delta_e = std::max(max_delta_e, de);
    sum_delta_e += de;
    ++cells;
    if (de > 1e-3) ++cells_above_1e_3;
  }
  void merge(const Stats& o) {
    max_delta_e = std::max(max_delta_e, o.max_delta_e);
    sum_delta_e += o.sum_delta_e;
    cells += o.cells;
    cells_above_1e_3 += o.cells_above_1e_3;
    evaluations += o.evaluations;
    non_finite += o.non_finite;
  }
};

class TableBuilder {
 public:
  TableBuilder(const Observer& obs, int res)
      : obs_(obs),
        lab_{obs.white},
        res_(res),
        srgb_to_xyz_(inverse(kXyzToSrgb)),
        coeffs_(std::size_t(3) * res * res * res * 3, 0.0f) {
    for (int k = 0; k < res; ++k) z_.push_back(smoothstep(smoothstep(double(k) / (res - 1))));
  }

  const std::vector<double>& z_nodes() const { return z_; }
  const std::vector<float>& coeffs() const { return coeffs_; }

  Vec3d target_lab(int table, int xi, int yi, int zi) const {
    const double z = z_[zi];
    Vec3d rgb;
    rgb[table] = z;
    rgb[(table + 1) % 3] = z * xi / double(res_ - 1);
    rgb[(table + 2) % 3] = z * yi / double(res_ - 1);
    return lab_(mul(srgb_to_xyz_, rgb));
  }

  // Solves one cell from the starting point `coef` (falling back to `neighbour`, a solved
  // neighbour's coefficients), overwrites `coef` with the solution and stores it.
  void solve(int table, int xi, int yi, int zi, const Vec3d& neighbour, Vec3d& coef,
             Stats& stats) {
    const double de =
        fit_cell(obs_, lab_, target_lab(table, xi, yi, zi), neighbour, coef, stats.evaluations);
    if (!std::isfinite(de) || !std::isfinite(coef[0]) || !std::isfinite(coef[1]) ||
        !std::isfinite(coef[2]))
      ++stats.non_finite;
    stats.add(de);
    store(table, xi, yi, zi, coef);
  }

  // The (x, y) plane at z index k0, by continuation from the grey corner (x = y = 1), whose
  // solution is the constant S⁻¹(z). Row by row from y = 1 down, each row along x from 1 down;
  // a cell starts from its neighbour in the previous row (or, at x = 1, in the same column).
  void solve_start_plane(int table, int k0, std::vector<Vec3d>& plane, Stats& stats) {
    const int n = res_;
    std::vector<Vec3d> prev_row(n);
    for (int yi = n - 1; yi >= 0; --yi) {
      std::vector<Vec3d> row(n);
      for (int xi = n - 1; xi >= 0; --xi) {
        Vec3d c;
        if (yi == n - 1 && xi == n - 1)
          c = {0, 0, inverse_sigmoid(z_[k0])};
        else if (yi == n - 1)
          c = row[xi + 1];
        else
          c = prev_row[xi];
        const Vec3d neighbour = c;
        solve(table, xi, yi, k0, neighbour, c, stats);
        row[xi] = c;
        plane[std::size_t(yi) * n + xi] = c;
      }
      prev_row = row;
    }
  }

  // One (x, y) column: from the start plane up to z = 1 and down to z = 0.
  void solve_column(int table, int xi, int yi, int k0, const Vec3d& start, Stats& stats) {
    for (const int dir : {+1, -1}) {
      // Each cell starts from the secant extrapolation of the two previous solutions in z
      // (a first-order predictor), which saves about one LM iteration per cell over starting
      // from the previous solution alone.
      Vec3d prev = start, c = start;
      for (int zi = k0 + dir; zi >= 0 && zi < res_; zi += dir) {
        const int zp = zi - dir, zpp = zi - 2 * dir;
        Vec3d guess = c;
        if (zi != k0 + dir) {
          const double f = (z_[zi] - z_[zp]) / (z_[zp] - z_[zpp]);
          for (int j = 0; j < 3; ++j) guess[j] = c[j] + f * (c[j] - prev[j]);
        }
        prev = c;
        c = guess;
        solve(table, xi, yi, zi, prev, c, stats);
      }
    }
  }

  Stats build(int threads) {
    Stats total;
    // z ≈ 0.2 (k0 = res/5 before warping): bright enough that no colour of the plane saturates
    // the sigmoid, dark enough that the saturated colours of the plane are reachable.
    const int k0 = res_ / 5;
    for (int table = 0; table < 3; ++table) {
      std::vector<Vec3d> plane(std::size_t(res_) * res_);
      solve_start_plane(table, k0, plane, total);
      std::atomic<int> next{0};
      std::vector<Stats> per_thread(threads);
      auto worker = [&](int id) {
        for (int col; (col = next.fetch_add(1)) < res_ * res_;) {
          const int yi = col / res_, xi = col % res_;
          solve_column(table, xi, yi, k0, plane[col], per_thread[id]);
        }
      };
      std::vector<std::thread> pool;
      for (int id = 1; id < threads; ++id) pool.emplace_back(worker, id);
      worker(0);
      for (auto& th : pool) th.join();
      for (const auto& s : per_thread) total.merge(s);
    }
    return total;
  }

 private:
  // Converts p(t) = A t² + B t + C, t = (λ − λc)/h, to c0 λ² + c1 λ + c2 with λ in nm.
  void store(int table, int xi, int yi, int zi, const Vec3d& abc) {
    const double h = kLambdaHalfWidthNm, lc = kLambdaCentreNm;
    const double a = abc[0], b = abc[1], c = abc[2];
    const double c0 = a / (h * h);
    const double c1 = b / h - 2 * a * lc / (h * h);
    const double c2 = c - b * lc / h + a * lc * lc / (h * h);
    const std::size_t i = ((((std::size_t(table) * res_ + zi) * res_ + yi) * res_) + xi) * 3;
    coeffs_[i + 0] = float(c0);
    coeffs_[i + 1] = float(c1);
    coeffs_[i + 2] = float(c2);
  }

  const Observer& obs_;
  Lab lab_;
  int res_;
  Mat3d srgb_to_xyz_;
  std::vector<double> z_;
  std::vector<float> coeffs_;
};

void write_table(const std::string& path, int res, const std::vector<double>& z,
                 const std::vector<float>& coeffs) {
  // Write to a temporary name and rename, so an interrupted run never leaves a truncated table
  // that a later build would embed.
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(tmp + ": cannot open for writing: " + std::strerror(errno));
    const std::uint32_t header[2] = {kFormatVersion, std::uint32_t(res)};
    out.write(kMagic, sizeof kMagic);
    out.write(reinterpret_cast<const char*>(header), sizeof header);
    std::vector<float> zf(z.begin(), z.end());
    out.write(reinterpret_cast<const char*>(zf.data()), std::streamsize(zf.size() * sizeof(float)));
    out.write(reinterpret_cast<const char*>(coeffs.data()),
              std::streamsize(coeffs.size() * sizeof(float)));
    out.flush();
    if (!out) throw std::runtime_error(tmp + ": write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(path + ": cannot rename " + tmp + ": " + std::strerror(errno));
}

int parse_int(const std::string& flag, const char* text, int lo, int hi) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || errno != 0 || v < lo || v > hi)
    throw std::invalid_argument(flag + " expects an integer in [" + std::to_string(lo) + ", " +
                                std::to_string(hi) + "], got '" + text + "'");
  return int(v);
}

Options parse_args(int argc, char** argv) {
  Options opt;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--res" || a == "--threads") {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      if (a == "--res")
        opt.res = parse_int(a, argv[++i], 3, 256);
      else
        opt.threads = parse_int(a, argv[++i], 0, 256);
    } else if (!a.empty() && a[0] == '-') {
      throw std::invalid_argument("unknown option '" + a + "'");
    } else {
      positional.push_back(a);
    }
  }
  if (positional.size() != 3)
    throw std::invalid_argument("expected 3 arguments: CMF_CSV D65_CSV OUTPUT");
  opt.cmf_path = positional[0];
  opt.d65_path = positional[1];
  opt.output_path = positional[2];
  return opt;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  try {
    opt = parse_args(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr,
                 "rgb2spec_opt: %s\nusage: rgb2spec_opt CMF_CSV D65_CSV OUTPUT [--res N] "
                 "[--threads N]\n",
                 e.what());
    return 2;
  }
  try {
    const Observer obs = load_observer(opt.cmf_path, opt.d65_path);
    int threads = opt.threads > 0 ? opt.threads : int(std::thread::hardware_concurrency());
    threads = std::clamp(threads, 1, 64);
    TableBuilder builder(obs, opt.res);
    const Stats stats = builder.build(threads);
    if (stats.non_finite > 0)
      throw std::runtime_error(std::to_string(stats.non_finite) +
                               " cells have non-finite coefficients; no table written");
    write_table(opt.output_path, opt.res, builder.z_nodes(), builder.coeffs());
    std::printf(
        "rgb2spec_opt: %d^3 x 3 cells, CIE76 dE at the nodes: max %.3g, mean %.3g, %ld cells "
        "above 1e-3, %.2f integrations per cell -> %s\n",
        opt.res, stats.max_delta_e, stats.sum_delta_e / double(std::max(stats.cells, 1L)),
        stats.cells_above_1e_3, double(stats.evaluations) / double(std::max(stats.cells, 1L)),
        opt.output_path.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rgb2spec_opt: %s\n", e.what());
    return 1;
  }
}
