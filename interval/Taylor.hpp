// Truncated Taylor series in one variable with interval coefficients: c[k] encloses f^(k)(x)/k!
// over the interval x the series was seeded on. One evaluation gives every derivative up to N at
// a cost quadratic in N (nested duals would pay 3^N per product).
#pragma once

#include <array>

#include "interval/Interval.hpp"

namespace cdpr {

template <int N>
struct Taylor {
  std::array<Interval, N + 1> c{};

  Taylor() = default;
  Taylor(double x) { c[0] = Interval(x); }  // NOLINT(google-explicit-constructor): a constant

  static Taylor variable(const Interval& x) {
    Taylor t;
    t.c[0] = x;
    if (N > 0) t.c[1] = Interval(1.0);
    return t;
  }
  // The k-th derivative, k! c[k].
  Interval derivative(int k) const {
    double factorial = 1;
    for (int j = 2; j <= k; ++j) factorial *= j;
    return c[k] * factorial;
  }
};

template <int N>
Taylor<N> operator+(const Taylor<N>& a, const Taylor<N>& b) {
  Taylor<N> r;
  for (int k = 0; k <= N; ++k) r.c[k] = a.c[k] + b.c[k];
  return r;
}
template <int N>
Taylor<N> operator-(const Taylor<N>& a, const Taylor<N>& b) {
  Taylor<N> r;
  for (int k = 0; k <= N; ++k) r.c[k] = a.c[k] - b.c[k];
  return r;
}
template <int N>
Taylor<N> operator*(const Taylor<N>& a, const Taylor<N>& b) {
  Taylor<N> r;
  for (int k = 0; k <= N; ++k)
    for (int j = 0; j <= k; ++j) r.c[k] += a.c[j] * b.c[k - j];
  return r;
}
template <int N>
Taylor<N> operator/(const Taylor<N>& a, const Taylor<N>& b) {
  Taylor<N> q;
  for (int k = 0; k <= N; ++k) {
    Interval s = a.c[k];
    for (int j = 1; j <= k; ++j) s -= b.c[j] * q.c[k - j];
    q.c[k] = s / b.c[0];
  }
  return q;
}
template <int N>
Taylor<N> sqrt(const Taylor<N>& a) {
  Taylor<N> r;
  r.c[0] = sqrt(a.c[0]);
  for (int k = 1; k <= N; ++k) {
    Interval s = a.c[k];
    for (int j = 1; j < k; ++j) s -= r.c[j] * r.c[k - j];
    r.c[k] = s / (2.0 * r.c[0]);
  }
  return r;
}
template <int N>
Taylor<N> operator+(const Taylor<N>& a, double b) {
  Taylor<N> r = a;
  r.c[0] = r.c[0] + b;
  return r;
}
template <int N>
Taylor<N> operator+(double a, const Taylor<N>& b) {
  return b + a;
}
template <int N>
Taylor<N> operator-(const Taylor<N>& a, double b) {
  return a + (-b);
}
template <int N>
Taylor<N> operator*(const Taylor<N>& a, double b) {
  return b * a;
}
template <int N>
Taylor<N> operator*(double a, const Taylor<N>& b) {
  Taylor<N> r;
  for (int k = 0; k <= N; ++k) r.c[k] = a * b.c[k];
  return r;
}
template <int N>
Taylor<N> operator/(double a, const Taylor<N>& b) {
  return Taylor<N>(a) / b;
}

}  // namespace cdpr
