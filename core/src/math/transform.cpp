#include "spectra/math/transform.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace spectra {

namespace {

using Matrix = Transform::Matrix;

Matrix identity_matrix() {
  Matrix m{};
  for (int i = 0; i < 4; ++i) m[i][i] = 1.0;
  return m;
}

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix r{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}

// Gauss-Jordan elimination with partial pivoting.
Matrix invert(const Matrix& m) {
  Matrix a = m, inv = identity_matrix();
  for (int c = 0; c < 4; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::fabs(a[r][c]) > std::fabs(a[pivot][c])) pivot = r;
    if (std::fabs(a[pivot][c]) < 1e-300) throw std::invalid_argument("transform is singular");
    std::swap(a[c], a[pivot]);
    std::swap(inv[c], inv[pivot]);
    const double d = 1.0 / a[c][c];
    for (int j = 0; j < 4; ++j) a[c][j] *= d, inv[c][j] *= d;
    for (int r = 0; r < 4; ++r) {
      if (r == c) continue;
      const double f = a[r][c];
      for (int j = 0; j < 4; ++j) a[r][j] -= f * a[c][j], inv[r][j] -= f * inv[c][j];
    }
  }
  return inv;
}

}  // namespace

Transform::Transform() : m_(identity_matrix()), inv_(identity_matrix()) {}

Transform::Transform(const Matrix& m) : m_(m), inv_(invert(m)) {}

Transform Transform::translate(Vec3 d) {
  Matrix m = identity_matrix();
  m[0][3] = d.x, m[1][3] = d.y, m[2][3] = d.z;
  return Transform(m);
}

Transform Transform::scale(Vec3 s) {
  Matrix m = identity_matrix();
  m[0][0] = s.x, m[1][1] = s.y, m[2][2] = s.z;
  return Transform(m);
}

Transform Transform::rotate(Vec3 axis_f, double angle_degrees) {
  double ax = axis_f.x, ay = axis_f.y, az = axis_f.z;
  const double len = std::sqrt(ax * ax + ay * ay + az * az);
  if (len == 0) throw std::invalid_argument("rotation axis is zero");
  ax /= len, ay /= len, az /= len;
  const double theta = angle_degrees * M_PI / 180.0;
  const double s = std::sin(theta), c = std::cos(theta), t = 1 - c;
  Matrix m = identity_matrix();
  m[0][0] = t * ax * ax + c;
  m[0][1] = t * ax * ay - s * az;
  m[0][2] = t * ax * az + s * ay;
  m[1][0] = t * ax * ay + s * az;
  m[1][1] = t * ay * ay + c;
  m[1][2] = t * ay * az - s * ax;
  m[2][0] = t * ax * az - s * ay;
  m[2][1] = t * ay * az + s * ax;
  m[2][2] = t * az * az + c;
  return Transform(m);
}

Transform Transform::look_at(Vec3 origin, Vec3 target, Vec3 up) {
  auto sub = [](Vec3 a, Vec3 b) { return std::array<double, 3>{double(a.x) - b.x, double(a.y) - b.y, double(a.z) - b.z}; };
  auto norm3 = [](std::array<double, 3> v) {
    const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (l == 0) throw std::invalid_argument("lookat: degenerate direction");
    return std::array<double, 3>{v[0] / l, v[1] / l, v[2] / l};
  };
  auto cross3 = [](std::array<double, 3> a, std::array<double, 3> b) {
    return std::array<double, 3>{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                                 a[0] * b[1] - a[1] * b[0]};
  };
  const auto dir = norm3(sub(target, origin));
  const auto left = norm3(cross3({up.x, up.y, up.z}, dir));
  const auto new_up = cross3(dir, left);
  Matrix m = identity_matrix();
  for (int i = 0; i < 3; ++i) {
    m[i][0] = left[i];
    m[i][1] = new_up[i];
    m[i][2] = dir[i];
  }
  m[0][3] = origin.x, m[1][3] = origin.y, m[2][3] = origin.z;
  return Transform(m);
}

Transform Transform::operator*(const Transform& o) const {
  Transform r;
  r.m_ = multiply(m_, o.m_);
  r.inv_ = multiply(o.inv_, inv_);
  return r;
}

Transform Transform::inverse() const {
  Transform r;
  r.m_ = inv_;
  r.inv_ = m_;
  return r;
}

Vec3 Transform::apply_point(Vec3 p) const {
  double r[4];
  for (int i = 0; i < 4; ++i) r[i] = m_[i][0] * p.x + m_[i][1] * p.y + m_[i][2] * p.z + m_[i][3];
  const double w = r[3] == 0 ? 1.0 : 1.0 / r[3];
  return Vec3(float(r[0] * w), float(r[1] * w), float(r[2] * w));
}

Vec3 Transform::apply_vector(Vec3 v) const {
  return Vec3(float(m_[0][0] * v.x + m_[0][1] * v.y + m_[0][2] * v.z),
              float(m_[1][0] * v.x + m_[1][1] * v.y + m_[1][2] * v.z),
              float(m_[2][0] * v.x + m_[2][1] * v.y + m_[2][2] * v.z));
}

Vec3 Transform::apply_normal(Vec3 n) const {
  return Vec3(float(inv_[0][0] * n.x + inv_[1][0] * n.y + inv_[2][0] * n.z),
              float(inv_[0][1] * n.x + inv_[1][1] * n.y + inv_[2][1] * n.z),
              float(inv_[0][2] * n.x + inv_[1][2] * n.y + inv_[2][2] * n.z));
}

double Transform::determinant3() const {
  const auto& m = m_;
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

bool Transform::is_identity() const { return m_ == identity_matrix(); }

std::string Transform::to_string() const {
  std::ostringstream os;
  os << "Transform[";
  for (int i = 0; i < 4; ++i) {
    os << (i ? "; " : "");
    for (int j = 0; j < 4; ++j) os << (j ? " " : "") << m_[i][j];
  }
  os << "]";
  return os.str();
}

}  // namespace spectra
