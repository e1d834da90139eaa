// Forward-mode automatic differentiation scalar with N directional derivatives.
//
// The model equations are templates on their scalar type; evaluating them with Dual<double, N>
// gives exact first derivatives, and Dual<Dual<double, N>, N> gives second derivatives, from the
// same source that is evaluated in double. Kept here (instead of using ceres::Jet) because model/
// must not depend on a solver library; ceres::Jet still works with the templates from outside.
#pragma once

#include <array>
#include <cmath>
#include <type_traits>

namespace cdpr {

template <typename T, int N>
struct Dual {
  T v{};                 // value
  std::array<T, N> d{};  // derivatives with respect to the N seeded variables

  Dual() = default;
  // Implicit from a constant: lets the templated model mix doubles and duals freely.
  Dual(double c) : v(c) {}  // NOLINT(google-explicit-constructor)
  template <typename U = T, typename = std::enable_if_t<!std::is_same_v<U, double>>>
  Dual(const T& c) : v(c) {}  // NOLINT(google-explicit-constructor)

  // The variable number k: value x, derivative 1 in direction k.
  static Dual variable(const T& x, int k) {
    Dual r(x);
    r.d[k] = T(1.0);
    return r;
  }

  Dual& operator+=(const Dual& b) { return *this = *this + b; }
  Dual& operator-=(const Dual& b) { return *this = *this - b; }
  Dual& operator*=(const Dual& b) { return *this = *this * b; }
  Dual& operator/=(const Dual& b) { return *this = *this / b; }
};

// Plain value of any scalar, for error messages.
inline double valueOf(double x) { return x; }
template <typename T, int N>
double valueOf(const Dual<T, N>& x) {
  return valueOf(x.v);
}

// The innermost value of a scalar: a double, or the interval of an interval dual.
inline double baseScalar(double x) { return x; }
template <typename T, int N>
auto baseScalar(const Dual<T, N>& x) {
  return baseScalar(x.v);
}

// What the templated model asks of a base scalar (see baseScalar) to choose between formulas
// that are equal in exact arithmetic. A double decides by its value; an interval
// (interval/Interval.hpp) only when the property holds for all its points, so that the formula
// chosen is valid on all of it.
inline bool certainlyPositive(double x) { return x > 0; }
inline bool certainlyNegative(double x) { return x < 0; }
inline bool exactlyZero(double x) { return x == 0; }
inline double magnitudeBound(double x) { return std::abs(x); }
// Where the model switches to a series for asinh(s) / s (IrvineCable.hpp).
inline double asinhSeriesRadius(double) { return 0.1; }
// Whether the scalar encloses errors (intervals) rather than rounds them.
inline bool enclosesErrors(double) { return false; }

// A truncated series r(s) with |error| <= E, |error'| <= Ep, |error''| <= Epp: nothing to add in
// floating point, where the caller keeps the error below rounding; intervals add it
// (interval/Interval.hpp).
inline double withTruncationError(double r, double, double, double, double) { return r; }
template <typename T, int N>
Dual<T, N> withTruncationError(const Dual<T, N>& r, const Dual<T, N>&, double, double, double) {
  return r;
}

// Applies the chain rule: the result has value fx and derivative dfx * x'.
template <typename T, int N>
Dual<T, N> chain(const Dual<T, N>& x, const T& fx, const T& dfx) {
  Dual<T, N> r(fx);
  for (int k = 0; k < N; ++k) r.d[k] = dfx * x.d[k];
  return r;
}

template <typename T, int N>
Dual<T, N> operator+(const Dual<T, N>& a, const Dual<T, N>& b) {
  Dual<T, N> r(a.v + b.v);
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] + b.d[k];
  return r;
}
template <typename T, int N>
Dual<T, N> operator-(const Dual<T, N>& a, const Dual<T, N>& b) {
  Dual<T, N> r(a.v - b.v);
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] - b.d[k];
  return r;
}
template <typename T, int N>
Dual<T, N> operator-(const Dual<T, N>& a) {
  Dual<T, N> r(-a.v);
  for (int k = 0; k < N; ++k) r.d[k] = -a.d[k];
  return r;
}
template <typename T, int N>
Dual<T, N> operator*(const Dual<T, N>& a, const Dual<T, N>& b) {
  Dual<T, N> r(a.v * b.v);
  for (int k = 0; k < N; ++k) r.d[k] = a.v * b.d[k] + a.d[k] * b.v;
  return r;
}
template <typename T, int N>
Dual<T, N> operator/(const Dual<T, N>& a, const Dual<T, N>& b) {
  const T inv = T(1.0) / b.v;
  const T q = a.v * inv;
  Dual<T, N> r(q);
  for (int k = 0; k < N; ++k) r.d[k] = (a.d[k] - q * b.d[k]) * inv;
  return r;
}

// Mixed operations with a plain double avoid building a constant dual.
template <typename T, int N>
Dual<T, N> operator+(const Dual<T, N>& a, double b) {
  Dual<T, N> r = a;
  r.v = r.v + b;
  return r;
}
template <typename T, int N>
Dual<T, N> operator+(double a, const Dual<T, N>& b) {
  return b + a;
}
template <typename T, int N>
Dual<T, N> operator-(const Dual<T, N>& a, double b) {
  return a + (-b);
}
template <typename T, int N>
Dual<T, N> operator-(double a, const Dual<T, N>& b) {
  return -b + a;
}
template <typename T, int N>
Dual<T, N> operator*(const Dual<T, N>& a, double b) {
  Dual<T, N> r(a.v * b);
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] * b;
  return r;
}
template <typename T, int N>
Dual<T, N> operator*(double a, const Dual<T, N>& b) {
  return b * a;
}
// Each part divided (not multiplied by a rounded 1 / b), so that interval duals stay enclosures.
template <typename T, int N>
Dual<T, N> operator/(const Dual<T, N>& a, double b) {
  Dual<T, N> r(a.v / b);
  for (int k = 0; k < N; ++k) r.d[k] = a.d[k] / b;
  return r;
}
template <typename T, int N>
Dual<T, N> operator/(double a, const Dual<T, N>& b) {
  return Dual<T, N>(a) / b;
}

template <typename T, int N>
Dual<T, N> sqrt(const Dual<T, N>& x) {
  using std::sqrt;
  const T s = sqrt(x.v);
  return chain(x, s, T(0.5) / s);
}
template <typename T, int N>
Dual<T, N> asinh(const Dual<T, N>& x) {
  using std::asinh;
  using std::sqrt;
  return chain(x, asinh(x.v), T(1.0) / sqrt(T(1.0) + x.v * x.v));
}
// The sine and cosine of one angle together: a scalar whose sin and cos cost a directed-rounding
// evaluation each (an interval) computes them once, and a dual builds both from one pair of its
// value's, where sin and cos apart would evaluate the pair twice at every level of nesting.
template <typename T>
struct SinCos {
  T sin, cos;
};
template <typename T>
SinCos<T> sinCos(const T& x) {
  using std::cos;
  using std::sin;
  return {sin(x), cos(x)};
}
template <typename T, int N>
SinCos<Dual<T, N>> sinCos(const Dual<T, N>& x) {
  const SinCos<T> v = sinCos(x.v);
  return {chain(x, v.sin, v.cos), chain(x, v.cos, -v.sin)};
}

template <typename T, int N>
Dual<T, N> sin(const Dual<T, N>& x) {
  using std::cos;
  using std::sin;
  return chain(x, sin(x.v), cos(x.v));
}
template <typename T, int N>
Dual<T, N> cos(const Dual<T, N>& x) {
  using std::cos;
  using std::sin;
  return chain(x, cos(x.v), -sin(x.v));
}

// y = f(a_0(.), ..., a_{M-1}(.)) for second-order duals a_m, from f's value, gradient f_m and
// Hessian f_mn (in base scalars S): first and second derivatives by the chain rule.
template <typename S, int K, int M>
Dual<Dual<S, K>, K> composeSecondOrder(const S& f, const std::array<S, M>& grad,
                                       const std::array<std::array<S, M>, M>& hess,
                                       const std::array<const Dual<Dual<S, K>, K>*, M>& a) {
  Dual<Dual<S, K>, K> r{Dual<S, K>(f)};
  for (int k = 0; k < K; ++k) {
    S inner(0.0);
    for (int m = 0; m < M; ++m) inner = inner + grad[m] * a[m]->v.d[k];
    r.v.d[k] = inner;
  }
  for (int j = 0; j < K; ++j) {
    S outer(0.0);
    for (int m = 0; m < M; ++m) outer = outer + grad[m] * a[m]->d[j].v;
    r.d[j].v = outer;
    for (int k = 0; k < K; ++k) {
      S s(0.0);
      for (int m = 0; m < M; ++m) {
        s = s + grad[m] * a[m]->d[j].d[k];
        if (exactlyZero(a[m]->d[j].v)) continue;
        for (int n = 0; n < M; ++n) s = s + hess[m][n] * a[m]->d[j].v * a[n]->v.d[k];
      }
      r.d[j].d[k] = s;
    }
  }
  return r;
}

}  // namespace cdpr
