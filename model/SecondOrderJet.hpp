// A scalar with its first and second derivatives in N variables, the second stored once per pair
// (the upper triangle): what a dual of duals (Dual<Dual<T, N>, N>) computes, without its
// repeated parts (both orders of each mixed derivative, and the first derivatives twice). A
// product then takes about 1 + 2N + 2N(N + 1) multiplications of T, where the nested dual takes
// (2N + 1)(N + 1): 161 against 289 for N = 8. For the templated model where only the second
// derivatives along a few directions are wanted (the certifier's pose cells).
#pragma once

#include <array>
#include <cmath>

#include "model/Dual.hpp"

namespace cdpr {

template <typename T, int N>
struct SecondOrderJet {
  static constexpr int kPairs = N * (N + 1) / 2;
  // The pairs a <= b in the order (0, 0), (0, 1), ..., (0, N - 1), (1, 1), ...
  static constexpr int pair(int a, int b) { return a * N - a * (a - 1) / 2 + (b - a); }

  T v{};                      // value
  std::array<T, N> g{};       // first derivatives
  std::array<T, kPairs> h{};  // second derivatives, d2 / (d_a d_b) for a <= b

  SecondOrderJet() = default;
  SecondOrderJet(double c) : v(c) {}  // NOLINT(google-explicit-constructor): a constant
  template <typename U = T, typename = std::enable_if_t<!std::is_same_v<U, double>>>
  SecondOrderJet(const T& c) : v(c) {}  // NOLINT(google-explicit-constructor)

  SecondOrderJet& operator+=(const SecondOrderJet& b) { return *this = *this + b; }
  SecondOrderJet& operator-=(const SecondOrderJet& b) { return *this = *this - b; }
  SecondOrderJet& operator*=(const SecondOrderJet& b) { return *this = *this * b; }
  SecondOrderJet& operator/=(const SecondOrderJet& b) { return *this = *this / b; }
};

template <typename T, int N>
double valueOf(const SecondOrderJet<T, N>& x) {
  return valueOf(x.v);
}
template <typename T, int N>
auto baseScalar(const SecondOrderJet<T, N>& x) {
  return baseScalar(x.v);
}

// f(x) for f(x.v) = f0, f'(x.v) = f1, f''(x.v) = f2.
template <typename T, int N>
SecondOrderJet<T, N> chain(const SecondOrderJet<T, N>& x, const T& f0, const T& f1, const T& f2) {
  SecondOrderJet<T, N> r(f0);
  for (int a = 0; a < N; ++a) r.g[a] = f1 * x.g[a];
  for (int a = 0, ab = 0; a < N; ++a)
    for (int b = a; b < N; ++b, ++ab) r.h[ab] = f1 * x.h[ab] + f2 * (x.g[a] * x.g[b]);
  return r;
}

// f applied to every part of a (value, first and second derivatives), or of a and b together.
template <typename T, int N, typename F>
SecondOrderJet<T, N> eachPart(const SecondOrderJet<T, N>& a, F f) {
  SecondOrderJet<T, N> r(f(a.v));
  for (int k = 0; k < N; ++k) r.g[k] = f(a.g[k]);
  for (int k = 0; k < r.kPairs; ++k) r.h[k] = f(a.h[k]);
  return r;
}
template <typename T, int N, typename F>
SecondOrderJet<T, N> eachPart(const SecondOrderJet<T, N>& a, const SecondOrderJet<T, N>& b, F f) {
  SecondOrderJet<T, N> r(f(a.v, b.v));
  for (int k = 0; k < N; ++k) r.g[k] = f(a.g[k], b.g[k]);
  for (int k = 0; k < r.kPairs; ++k) r.h[k] = f(a.h[k], b.h[k]);
  return r;
}

template <typename T, int N>
SecondOrderJet<T, N> operator+(const SecondOrderJet<T, N>& a, const SecondOrderJet<T, N>& b) {
  return eachPart(a, b, [](const T& x, const T& y) { return x + y; });
}
template <typename T, int N>
SecondOrderJet<T, N> operator-(const SecondOrderJet<T, N>& a, const SecondOrderJet<T, N>& b) {
  return eachPart(a, b, [](const T& x, const T& y) { return x - y; });
}
template <typename T, int N>
SecondOrderJet<T, N> operator-(const SecondOrderJet<T, N>& a) {
  return eachPart(a, [](const T& x) { return -x; });
}
template <typename T, int N>
SecondOrderJet<T, N> operator*(const SecondOrderJet<T, N>& a, const SecondOrderJet<T, N>& b) {
  SecondOrderJet<T, N> r(a.v * b.v);
  for (int k = 0; k < N; ++k) r.g[k] = a.v * b.g[k] + a.g[k] * b.v;
  for (int i = 0, ij = 0; i < N; ++i)
    for (int j = i; j < N; ++j, ++ij)
      r.h[ij] = a.v * b.h[ij] + a.h[ij] * b.v + a.g[i] * b.g[j] + a.g[j] * b.g[i];
  return r;
}
// From a = q b: q' = (a' - q b') / b and q'' = (a'' - q b'' - q'_i b'_j - q'_j b'_i) / b.
template <typename T, int N>
SecondOrderJet<T, N> operator/(const SecondOrderJet<T, N>& a, const SecondOrderJet<T, N>& b) {
  const T inv = T(1.0) / b.v;
  SecondOrderJet<T, N> r(a.v * inv);
  for (int k = 0; k < N; ++k) r.g[k] = (a.g[k] - r.v * b.g[k]) * inv;
  for (int i = 0, ij = 0; i < N; ++i)
    for (int j = i; j < N; ++j, ++ij)
      r.h[ij] = (a.h[ij] - r.v * b.h[ij] - r.g[i] * b.g[j] - r.g[j] * b.g[i]) * inv;
  return r;
}

template <typename T, int N>
SecondOrderJet<T, N> operator+(const SecondOrderJet<T, N>& a, double b) {
  SecondOrderJet<T, N> r = a;
  r.v = r.v + b;
  return r;
}
template <typename T, int N>
SecondOrderJet<T, N> operator+(double a, const SecondOrderJet<T, N>& b) {
  return b + a;
}
template <typename T, int N>
SecondOrderJet<T, N> operator-(const SecondOrderJet<T, N>& a, double b) {
  return a + (-b);
}
template <typename T, int N>
SecondOrderJet<T, N> operator-(double a, const SecondOrderJet<T, N>& b) {
  return -b + a;
}
template <typename T, int N>
SecondOrderJet<T, N> operator*(const SecondOrderJet<T, N>& a, double b) {
  return eachPart(a, [b](const T& x) { return x * b; });
}
template <typename T, int N>
SecondOrderJet<T, N> operator*(double a, const SecondOrderJet<T, N>& b) {
  return b * a;
}
// Each part divided (not multiplied by a rounded 1 / b), so that interval jets stay enclosures.
template <typename T, int N>
SecondOrderJet<T, N> operator/(const SecondOrderJet<T, N>& a, double b) {
  return eachPart(a, [b](const T& x) { return x / b; });
}
template <typename T, int N>
SecondOrderJet<T, N> operator/(double a, const SecondOrderJet<T, N>& b) {
  return SecondOrderJet<T, N>(a) / b;
}

template <typename T, int N>
SecondOrderJet<T, N> sqrt(const SecondOrderJet<T, N>& x) {
  using std::sqrt;
  const T s = sqrt(x.v);
  const T d1 = T(0.5) / s;
  return chain(x, s, d1, -(d1 * (T(0.5) / x.v)));
}
template <typename T, int N>
SinCos<SecondOrderJet<T, N>> sinCos(const SecondOrderJet<T, N>& x) {
  const SinCos<T> v = sinCos(x.v);
  return {chain(x, v.sin, v.cos, -v.sin), chain(x, v.cos, -v.sin, -v.cos)};
}

}  // namespace cdpr
