#pragma once
// Small value types for geometry. The core keeps its own so that it depends on
// nothing; front ends convert to GLM where they need it.
#include <cmath>

namespace topmod {

struct Vec3 {
  double x = 0, y = 0, z = 0;

  constexpr Vec3() = default;
  constexpr Vec3(double x_, double y_, double z_) : x(x_), y(y_), z(z_) {}

  constexpr double& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  constexpr double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }

  constexpr Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  constexpr Vec3 operator-() const { return {-x, -y, -z}; }
  constexpr Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  constexpr Vec3 operator/(double s) const { return {x / s, y / s, z / s}; }
  constexpr Vec3& operator+=(const Vec3& o) {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  constexpr Vec3& operator-=(const Vec3& o) {
    x -= o.x;
    y -= o.y;
    z -= o.z;
    return *this;
  }
  constexpr Vec3& operator*=(double s) {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
  constexpr Vec3& operator/=(double s) {
    x /= s;
    y /= s;
    z /= s;
    return *this;
  }
  constexpr bool operator==(const Vec3&) const = default;
};

constexpr Vec3 operator*(double s, const Vec3& v) { return v * s; }
constexpr double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(const Vec3& v) { return std::sqrt(dot(v, v)); }
// Unit vector along v; the zero vector stays zero rather than becoming NaN.
inline Vec3 unit(const Vec3& v) {
  double l = length(v);
  return l > 0 ? v / l : Vec3{};
}
inline double distance(const Vec3& a, const Vec3& b) { return length(a - b); }
constexpr Vec3 lerp(const Vec3& a, const Vec3& b, double t) { return a + (b - a) * t; }

struct Vec2 {
  double u = 0, v = 0;
  constexpr Vec2() = default;
  constexpr Vec2(double u_, double v_) : u(u_), v(v_) {}
  constexpr Vec2 operator+(const Vec2& o) const { return {u + o.u, v + o.v}; }
  constexpr Vec2 operator-(const Vec2& o) const { return {u - o.u, v - o.v}; }
  constexpr Vec2 operator*(double s) const { return {u * s, v * s}; }
  constexpr Vec2 operator/(double s) const { return {u / s, v / s}; }
  constexpr Vec2& operator+=(const Vec2& o) {
    u += o.u;
    v += o.v;
    return *this;
  }
  constexpr bool operator==(const Vec2&) const = default;
};

}  // namespace topmod
