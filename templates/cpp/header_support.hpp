// The support code of every generated header: sign, the sines and cosines of all joint angles
// at once (AVX2 where the compiler targets it), and the row kernels of the tangent rows. eomgen
// copies this file into each header verbatim, from its line `namespace detail {` to the end,
// inside the header's namespace, so that the header stays self-contained. Compiled and
// unit-tested on its own by tests/generated/support_test.cpp, which includes it inside a
// namespace of its own after <cmath>, <cstring> and <limits>, as a header has them.
namespace detail {
/// sign(x): -1, 0 or 1, as the Coulomb friction term uses it.
template <class S>
S sign(const S& x) {
  return S(x > S(0) ? 1.0 : (x < S(0) ? -1.0 : 0.0));
}
/// s = sin(x), c = cos(x); for double one call to the C library's sincos where it has one
/// (clang++ does not fuse the two calls itself; g++ does).
template <class S>
void sin_cos(const S& x, S& s, S& c) {
  using std::cos;
  using std::sin;
  s = sin(x);
  c = cos(x);
}
#if defined(__GLIBC__)
inline void sin_cos(const double& x, double& s, double& c) { ::sincos(x, &s, &c); }
#endif
/// s[k] = sin(x[k]), c[k] = cos(x[k]) for every joint angle a function needs, in one call.
template <class S, int N>
void sin_cos(const S (&x)[N], S (&s)[N], S (&c)[N]) {
  for (int k = 0; k < N; ++k) sin_cos(x[k], s[k], c[k]);
}
/// For double with AVX2 (GCC's vector extensions, which clang++ has too), all N at once, four to a
/// vector: x = k pi/2 + r with |r| <= pi/4 (pi/2 in three parts that hold it to 2^-120, the first
/// two of 33 bits so that their products with k are exact for |x| <= 1e5), then Taylor polynomials
/// of sin r through r^17 and of cos r through r^16 in Estrin's scheme (the next terms are below
/// 1e-18) and the quadrant's signs. Angles beyond 1e5 rad, infinities and NaN go to std::sin and
/// std::cos. Within 4 ulp of the C library's sin and cos (tests/generated/support_test.cpp);
/// 6 angles take less than half the time of 6 sincos calls. Not under -ffast-math, whose
/// reassociation would undo the reduction, nor without AVX2, where the lanes' integer operations
/// are emulated: there each angle is one sincos call.
#if defined(__GNUC__) && defined(__AVX2__) && !defined(__FAST_MATH__)
template <int N>
__attribute__((always_inline)) inline void sin_cos(const double (&x)[N], double (&s)[N], double (&c)[N]) {
  typedef double d4 __attribute__((vector_size(32)));
  typedef long long i4 __attribute__((vector_size(32)));
  constexpr double two_over_pi = 0x1.45f306dc9c883p-1;
  constexpr double pi_2_a = 0x1.921fb544p+0, pi_2_b = 0x1.0b4611a6p-34, pi_2_c = 0x1.3198a2e037073p-69;
  constexpr double limit = 1e5;
  // 1/n!, exact to rounding: n! is an integer below 2^53 for n <= 18.
  constexpr double f3 = 1.0 / 6, f4 = 1.0 / 24, f5 = 1.0 / 120, f6 = 1.0 / 720, f7 = 1.0 / 5040, f8 = 1.0 / 40320,
                   f9 = 1.0 / 362880, f10 = 1.0 / 3628800, f11 = 1.0 / 39916800, f12 = 1.0 / 479001600,
                   f13 = 1.0 / 6227020800, f14 = 1.0 / 87178291200, f15 = 1.0 / 1307674368000,
                   f16 = 1.0 / 20922789888000, f17 = 1.0 / 355687428096000;
  const d4 zero = {0, 0, 0, 0};
  for (int b = 0; b < N; b += 4) {
    d4 xv = zero;
    for (int l = 0; l < 4 && b + l < N; ++l) xv[l] = x[b + l];
    // Angles beyond the limit, inf and NaN give garbage here (no traps) and are redone below.
    const d4 t = xv * two_over_pi;
    // t rounded to the nearest integer by adding and subtracting 1.5 2^52; the sum's low bits
    // are that integer (two's complement).
    const d4 shifted = t + 0x1.8p52;
    const d4 kd = shifted - 0x1.8p52;
    const i4 k = (i4)shifted;
    const d4 r = ((xv - kd * pi_2_a) - kd * pi_2_b) - kd * pi_2_c;
    // Estrin's scheme (a shorter chain than Horner's): z = r^2.
    const d4 z = r * r, z2 = z * z, z4 = z2 * z2;
    const d4 sin_z = ((f5 * z - f3) + (f9 * z - f7) * z2) + ((f13 * z - f11) + (f17 * z - f15) * z2) * z4;
    const d4 cos_z = ((1 - 0.5 * z) + (f4 - f6 * z) * z2) + ((f8 - f10 * z) + (f12 - f14 * z) * z2) * z4 + f16 * (z4 * z4);
    const d4 sin_r = r + r * z * sin_z, cos_r = cos_z;
    const i4 odd = (k & 1) != 0;
    const d4 sin_q = odd ? cos_r : sin_r, cos_q = odd ? sin_r : cos_r;
    const d4 sv = (k & 2) != 0 ? -sin_q : sin_q, cv = ((k + 1) & 2) != 0 ? -cos_q : cos_q;
    for (int l = 0; l < 4 && b + l < N; ++l) s[b + l] = sv[l], c[b + l] = cv[l];
  }
  for (int k = 0; k < N; ++k)
    if (!(std::abs(x[k]) <= limit)) s[k] = std::sin(x[k]), c[k] = std::cos(x[k]);
}
#endif
/// A row of W lanes: one tangent of the derivative routines, its lanes the joints' velocities and
/// positions (each joint's velocity, then its position), or of mass_matrix and dynamics_terms,
/// its lanes (h,) qdd_1, ..., qdd_n; the lanes past the last the row depends on zero. The routines
/// make each row whole from earlier ones, out = c * in, out += c * in, in loops over the lanes that
/// the compiler unrolls and vectorizes (four doubles at a time with AVX). Always inlined where the
/// compiler can be told: g++ called Eigen's array assignments out of line in routines of thousands
/// of statements.
#if defined(__GNUC__)
#define EOMGEN_ROW_INLINE __attribute__((always_inline)) inline
#else
#define EOMGEN_ROW_INLINE inline
#endif
// g++ -O2 kept each lane loop a loop; clang++ unrolls them itself (and was slower told to).
#if defined(__GNUC__) && !defined(__clang__)
#define EOMGEN_ROW_UNROLL _Pragma("GCC unroll 16")
#else
#define EOMGEN_ROW_UNROLL
#endif
template <class S, int W>
struct Row {
  alignas(alignof(S) > 32 ? alignof(S) : 32) S v[W];
};
/// out = c * in, in's lanes and then zeros (c = +-1 folds away once inlined); of a wider in, the
/// lanes out has (a row narrowed to the lanes its outputs need).
template <class S, int W, int V>
EOMGEN_ROW_INLINE void row_set(Row<S, W>& out, const S& c, const Row<S, V>& in) {
  constexpr int shared = V < W ? V : W;
EOMGEN_ROW_UNROLL
  for (int k = 0; k < shared; ++k) out.v[k] = c * in.v[k];
EOMGEN_ROW_UNROLL
  for (int k = shared; k < W; ++k) out.v[k] = S(0);
}
/// out += c * in over the lanes both have.
template <class S, int W, int V>
EOMGEN_ROW_INLINE void row_add(Row<S, W>& out, const S& c, const Row<S, V>& in) {
  constexpr int shared = V < W ? V : W;
EOMGEN_ROW_UNROLL
  for (int k = 0; k < shared; ++k) out.v[k] += c * in.v[k];
}
/// out = c * in plus x in lane L: row_set and row_lane_add in one pass.
template <int L, class S, int W, int V>
EOMGEN_ROW_INLINE void row_set_lane(Row<S, W>& out, const S& c, const Row<S, V>& in, const S& x) {
  row_set(out, c, in);
  out.v[L] += x;
}
/// out = 0.
template <class S, int W>
EOMGEN_ROW_INLINE void row_zero(Row<S, W>& out) {
EOMGEN_ROW_UNROLL
  for (int k = 0; k < W; ++k) out.v[k] = S(0);
}
/// out's lane L += x.
template <int L, class S, int W>
EOMGEN_ROW_INLINE void row_lane_add(Row<S, W>& out, const S& x) {
  static_assert(L < W, "a lane past the row");
  out.v[L] += x;
}
/// For double, the same four lanes at a time (two without AVX) in GCC's vector extensions
/// (clang++ has them too), which both compilers keep as vector operations: clang++ unrolled the
/// lane loops above into scalar code, twice as slow. No vector crosses a call (without AVX that
/// would change the ABI): each is copied in and out of the row.
#if defined(__GNUC__)
#if defined(__AVX__)
typedef double row_lanes __attribute__((vector_size(32)));  // four lanes
#else
typedef double row_lanes __attribute__((vector_size(16)));  // two, as SSE2 has them
#endif
constexpr int row_step = static_cast<int>(sizeof(row_lanes) / sizeof(double));
template <int W, int V>
EOMGEN_ROW_INLINE void row_set(Row<double, W>& out, const double& c, const Row<double, V>& in) {
  static_assert(V % 4 == 0 && W % 4 == 0, "rows of whole groups of four lanes");
  constexpr int shared = V < W ? V : W;
EOMGEN_ROW_UNROLL
  for (int k = 0; k < shared; k += row_step) {
    row_lanes x;
    std::memcpy(&x, in.v + k, sizeof x);
    x *= c;
    std::memcpy(out.v + k, &x, sizeof x);
  }
EOMGEN_ROW_UNROLL
  for (int k = shared; k < W; k += row_step) {
    const row_lanes zero = {};
    std::memcpy(out.v + k, &zero, sizeof zero);
  }
}
template <int W, int V>
EOMGEN_ROW_INLINE void row_add(Row<double, W>& out, const double& c, const Row<double, V>& in) {
  static_assert(V % 4 == 0 && W % 4 == 0, "rows of whole groups of four lanes");
  constexpr int shared = V < W ? V : W;
EOMGEN_ROW_UNROLL
  for (int k = 0; k < shared; k += row_step) {
    row_lanes x, y;
    std::memcpy(&x, in.v + k, sizeof x);
    std::memcpy(&y, out.v + k, sizeof y);
    y += c * x;
    std::memcpy(out.v + k, &y, sizeof y);
  }
}
// The lane's vector as one multiply-add, c * in + (x in lane L), instead of a product and an add.
template <int L, int W, int V>
EOMGEN_ROW_INLINE void row_set_lane(Row<double, W>& out, const double& c, const Row<double, V>& in, const double& x) {
  static_assert(L < W && V % 4 == 0 && W % 4 == 0, "a lane of a row of whole groups of four lanes");
  constexpr int shared = V < W ? V : W, at = L / row_step * row_step;
EOMGEN_ROW_UNROLL
  for (int k = 0; k < W; k += row_step) {
    row_lanes y = {}, lane = {};  // past in's lanes, zero (or x alone)
    if (k < shared) std::memcpy(&y, in.v + k, sizeof y);
    if (k == at) {
      lane[L % row_step] = x;
      y = c * y + lane;
    } else if (k < shared) {
      y *= c;
    }
    std::memcpy(out.v + k, &y, sizeof y);
  }
}
// The row's memory is written and read a vector at a time only: a lane stored alone and then read
// in a vector load stalls the load (no store forwarding), which g++, keeping rows in memory, hit
// once per row with a lane of its own.
template <int W>
EOMGEN_ROW_INLINE void row_zero(Row<double, W>& out) {
  static_assert(W % 4 == 0, "rows of whole groups of four lanes");
EOMGEN_ROW_UNROLL
  for (int k = 0; k < W; k += row_step) {
    const row_lanes zero = {};
    std::memcpy(out.v + k, &zero, sizeof zero);
  }
}
template <int L, int W>
EOMGEN_ROW_INLINE void row_lane_add(Row<double, W>& out, const double& x) {
  static_assert(L < W && W % 4 == 0, "a lane of a row of whole groups of four lanes");
  constexpr int k = L / row_step * row_step;
  row_lanes y, lane = {};  // a vector add: a lane's own add and insert were slower
  lane[L % row_step] = x;
  std::memcpy(&y, out.v + k, sizeof y);
  y += lane;
  std::memcpy(out.v + k, &y, sizeof y);
}
#endif

// Linear algebra of the contact functions, on any matrix type with (i, j) and any vector with [i]
// (Eigen's, fixed-size in a header), loops of counts fixed at compile time.

/// The paths of a tree of N entries: path[i][0..count[i]) are i's ancestors through `parent`
/// (parent[i] < i, -1 ending a path), nearest first. A constant expression: the loops over a path
/// then load independent indices, where following `parent` chains each load on the one before.
template <int N> struct TreePaths {
  int count[N];
  int path[N][N];
};
template <int N>
constexpr TreePaths<N> tree_paths(const int (&parent)[N]) {
  TreePaths<N> t{};
  for (int i = 0; i < N; ++i) {
    int c = 0;
    for (int j = parent[i]; j >= 0; j = parent[j]) t.path[i][c++] = j;
    t.count[i] = c;
  }
  return t;
}
/// M = L^T D L in place (Featherstone's LTDL factorization, "Rigid Body Dynamics Algorithms" 6.5)
/// over the tree of `paths`: M(k, j) is zero unless j is on k's path to the root. H's strictly
/// lower triangle becomes L's (its unit diagonal implied) and its diagonal D; the upper triangle is
/// left as it was. Only the entries on the paths are touched: a tree's factorization has no
/// fill-in. M positive definite: no pivots.
template <int N, class H>
void tree_ltdl(H& h, const TreePaths<N>& paths) {
  for (int k = N - 1; k >= 0; --k) {
    const auto inverse = 1 / h(k, k);  // one division per row (a division costs about ten products)
    const int* path = paths.path[k];
    for (int m = 0; m < paths.count[k]; ++m) {
      const int i = path[m];
      const auto a = h(k, i) * inverse;
      // i's path is the rest of k's.
      h(i, i) -= a * h(k, i);
      for (int n = m + 1; n < paths.count[k]; ++n) h(i, path[n]) -= a * h(k, path[n]);
      h(k, i) = a;
    }
  }
}
/// x = L^-T x with tree_ltdl's L (L^T y = x, from the leaves up).
template <int N, class H, class X>
void tree_solve_lt(const H& h, const TreePaths<N>& paths, X&& x) {
  for (int i = N - 1; i >= 0; --i)
    for (int m = 0; m < paths.count[i]; ++m) x[paths.path[i][m]] -= h(i, paths.path[i][m]) * x[i];
}
/// x = L^-1 D^-1 x with tree_ltdl's L and D (from the roots down).
template <int N, class H, class X>
void tree_solve_dl(const H& h, const TreePaths<N>& paths, X&& x) {
  for (int i = 0; i < N; ++i) {
    auto xi = x[i] / h(i, i);
    for (int m = 0; m < paths.count[i]; ++m) xi -= h(i, paths.path[i][m]) * x[paths.path[i][m]];
    x[i] = xi;
  }
}
/// x = M^-1 x with M = L^T D L of tree_ltdl.
template <int N, class H, class X>
void tree_solve(const H& h, const TreePaths<N>& paths, X&& x) {
  tree_solve_lt(h, paths, x);
  tree_solve_dl(h, paths, x);
}
/// Y = L^-T Y for the C columns of an N x C matrix at once, tree_solve_lt's steps each done on a row
/// of C: with a row-major Y every step is one short vector operation (the row it reads held in a
/// local array, which the compiler knows no other row aliases), where a column at a time chains
/// each step's load on the store before it.
template <int N, int C, class H, class Y>
void tree_solve_lt_columns(const H& h, const TreePaths<N>& paths, Y& y) {
  using T = typename std::decay<decltype(h(0, 0))>::type;
  T row[C];
  for (int i = N - 1; i >= 0; --i) {
    for (int c = 0; c < C; ++c) row[c] = y(i, c);
    for (int m = 0; m < paths.count[i]; ++m) {
      const int j = paths.path[i][m];
      const T a = h(i, j);
      for (int c = 0; c < C; ++c) y(j, c) -= a * row[c];
    }
  }
}
/// A = L L^T in place, A symmetric positive definite (N x N): its lower triangle becomes L's;
/// inverse[j] = 1 / L(j, j), for cholesky_solve. Column by column (each column's updates
/// independent of each other).
template <int N, class A, class D>
void cholesky(A& a, D& inverse) {
  using std::sqrt;
  for (int j = 0; j < N; ++j) {
    a(j, j) = sqrt(a(j, j));
    inverse[j] = 1 / a(j, j);
    for (int i = j + 1; i < N; ++i) a(i, j) *= inverse[j];
    for (int k = j + 1; k < N; ++k) {
      const auto l = a(k, j);
      for (int i = k; i < N; ++i) a(i, k) -= a(i, j) * l;
    }
  }
}
/// x = (L L^T)^-1 x with cholesky's L and inverse.
template <int N, class A, class D, class X>
void cholesky_solve(const A& l, const D& inverse, X&& x) {
  for (int k = 0; k < N; ++k) {  // L y = x, a column at a time
    x[k] *= inverse[k];
    for (int i = k + 1; i < N; ++i) x[i] -= l(i, k) * x[k];
  }
  for (int i = N - 1; i >= 0; --i) {  // L^T x = y
    auto xi = x[i];
    for (int k = i + 1; k < N; ++k) xi -= l(k, i) * x[k];
    x[i] = xi * inverse[i];
  }
}
/// The eigenvalues w and eigenvectors V (its columns) of a symmetric N x N matrix A, so that
/// A = V diag(w) V^T, by cyclic Jacobi rotations (Golub and Van Loan, "Matrix Computations",
/// 8.5.2): each zeroes one off-diagonal entry; sweeps over all of them until the off-diagonal part
/// is below eps times A's norm (quadratic convergence: 5 to 7 sweeps at N = 6 in double), at most
/// 30. A is destroyed (its diagonal becomes w). Accurate to eps |A| in every eigenvalue.
template <int N, class A, class V, class W>
void symmetric_eigen(A& a, V& v, W& w) {
  using std::abs;
  using std::sqrt;
  using T = typename std::decay<decltype(a(0, 0))>::type;
  T norm2(0);
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      norm2 += a(i, j) * a(i, j);
      v(i, j) = T(i == j ? 1 : 0);
    }
  const T eps = std::numeric_limits<T>::epsilon();
  for (int sweep = 0; sweep < 30; ++sweep) {
    T off(0);
    for (int i = 0; i < N; ++i)
      for (int j = i + 1; j < N; ++j) off += a(i, j) * a(i, j);
    if (!(off > eps * eps * norm2)) break;  // NaN stops too
    for (int p = 0; p < N; ++p)
      for (int q = p + 1; q < N; ++q) {
        if (a(p, q) == T(0)) continue;
        // The 2 x 2 symmetric Schur decomposition: c, s with t = s / c the smaller root of
        // t^2 + 2 tau t - 1 = 0.
        const T tau = (a(q, q) - a(p, p)) / (T(2) * a(p, q));
        const T t = (tau >= T(0) ? T(1) : T(-1)) / (abs(tau) + sqrt(T(1) + tau * tau));
        const T c = T(1) / sqrt(T(1) + t * t), s = t * c;
        for (int k = 0; k < N; ++k) {  // A J
          const T akp = a(k, p), akq = a(k, q);
          a(k, p) = c * akp - s * akq;
          a(k, q) = s * akp + c * akq;
        }
        for (int k = 0; k < N; ++k) {  // J^T (A J)
          const T apk = a(p, k), aqk = a(q, k);
          a(p, k) = c * apk - s * aqk;
          a(q, k) = s * apk + c * aqk;
        }
        a(p, q) = a(q, p) = T(0);
        for (int k = 0; k < N; ++k) {  // V J
          const T vkp = v(k, p), vkq = v(k, q);
          v(k, p) = c * vkp - s * vkq;
          v(k, q) = s * vkp + c * vkq;
        }
      }
  }
  for (int i = 0; i < N; ++i) w[i] = a(i, i);
}
// ---------------------------------------------------------------------------------------------
// Batches: the _batch functions evaluate one function at many states, a state to each SIMD lane
// of Lanes<T, W> (W values of T, each lane's arithmetic that of T), by instantiating the function
// on it. The header's code has no branch on data, so every lane takes the scalar function's own
// operations in its own order: a batch equals the scalar function state by state (the sines and
// cosines are the scalar path's too).
#if defined(__AVX512F__)
inline constexpr int lane_bytes = 64;
#elif defined(__AVX__)
inline constexpr int lane_bytes = 32;
#else
inline constexpr int lane_bytes = 16;
#endif
/// A batch's lanes of T: a vector register's worth (8 doubles with AVX-512, 4 with AVX, 2 else).
template <class T>
inline constexpr int batch_lanes = lane_bytes / int(sizeof(T));

#if defined(__GNUC__) && !defined(EOMGEN_NO_VECTOR_EXTENSIONS)
#define EOMGEN_LANE_VECTORS 1  // GCC's vector extensions, which clang++ has too
#endif
template <class T, int W>
struct Lanes {
  static_assert(std::is_floating_point<T>::value && W > 0, "Lanes: W > 0 lanes of a floating-point type");
  static constexpr int width = W;
#ifdef EOMGEN_LANE_VECTORS
  typedef T Values __attribute__((vector_size(sizeof(T) * W)));  // one operation for all lanes
#else
  struct Values {  // elsewhere an array, lane by lane
    T x[W];
    T& operator[](int l) { return x[l]; }
    const T& operator[](int l) const { return x[l]; }
  };
#endif
  Values v;

  Lanes() = default;
  /// Every lane x (the header's constants and Params).
  template <class U, class = typename std::enable_if<std::is_arithmetic<U>::value>::type>
  Lanes(U x) {
    for (int l = 0; l < W; ++l) v[l] = T(x);
  }
  T lane(int l) const { return v[l]; }
  void set_lane(int l, T x) { v[l] = x; }
  /// f(x) of each lane's x.
  template <class F>
  Lanes map(F f) const {
    Lanes r;
    for (int l = 0; l < W; ++l) r.v[l] = f(v[l]);
    return r;
  }
  friend Lanes operator+(const Lanes& a) { return a; }
  friend Lanes operator-(const Lanes& a) {
#ifdef EOMGEN_LANE_VECTORS
    Lanes r;
    r.v = -a.v;
    return r;
#else
    return a.map([](T x) { return -x; });
#endif
  }
#ifdef EOMGEN_LANE_VECTORS
#define EOMGEN_LANE_OPERATOR(op)                            \
  friend Lanes operator op(const Lanes& a, const Lanes& b) { \
    Lanes r;                                                \
    r.v = a.v op b.v;                                       \
    return r;                                               \
  }                                                         \
  Lanes& operator op##=(const Lanes& b) {                   \
    v = v op b.v;                                           \
    return *this;                                           \
  }
#else
#define EOMGEN_LANE_OPERATOR(op)                                       \
  friend Lanes operator op(const Lanes& a, const Lanes& b) {            \
    Lanes r;                                                           \
    for (int l = 0; l < W; ++l) r.v[l] = a.v[l] op b.v[l];             \
    return r;                                                          \
  }                                                                    \
  Lanes& operator op##=(const Lanes& b) {                              \
    for (int l = 0; l < W; ++l) v[l] = v[l] op b.v[l];                 \
    return *this;                                                      \
  }
#endif
  EOMGEN_LANE_OPERATOR(+)
  EOMGEN_LANE_OPERATOR(-)
  EOMGEN_LANE_OPERATOR(*)
  EOMGEN_LANE_OPERATOR(/)
#undef EOMGEN_LANE_OPERATOR
  friend Lanes sqrt(const Lanes& a) { return a.map([](T x) { using std::sqrt; return sqrt(x); }); }
  friend Lanes abs(const Lanes& a) { return a.map([](T x) { using std::abs; return abs(x); }); }
  friend Lanes sin(const Lanes& a) { return a.map([](T x) { using std::sin; return sin(x); }); }
  friend Lanes cos(const Lanes& a) { return a.map([](T x) { using std::cos; return cos(x); }); }
};
/// sign of each lane, as sign(x) of T.
template <class T, int W>
Lanes<T, W> sign(const Lanes<T, W>& x) {
  return x.map([](T y) { return sign(y); });
}
/// The sines and cosines of each lane by the scalar path for T (for double with AVX2 the vector
/// routine above, over the lanes as it runs over a function's angles).
template <class T, int W>
void sin_cos(const Lanes<T, W>& x, Lanes<T, W>& s, Lanes<T, W>& c) {
  T xs[W], ss[W], cs[W];
  for (int l = 0; l < W; ++l) xs[l] = x.v[l];
  sin_cos(xs, ss, cs);
  for (int l = 0; l < W; ++l) s.v[l] = ss[l], c.v[l] = cs[l];
}
/// The lanes of group `first` of a batch that hold states: m = min(W, n - first).
template <class L>
int lanes_used(std::ptrdiff_t left) {
  return left < L::width ? int(left) : L::width;
}
/// out[r] = column first + l of x in lane l < m, for every row r of out; the lanes past m repeat
/// the group's first state (a valid one: no inf or nan from them).
template <class V, class X>
void gather(V& out, const X& x, std::ptrdiff_t first, int m) {
  for (int l = 0; l < V::Scalar::width; ++l)
    for (int r = 0; r < int(out.rows()); ++r) out[r].set_lane(l, x(r, first + (l < m ? l : 0)));
}
/// Column first + l of out from lane l < m of r, its entries column by column from row `row`.
template <class Out, class R>
void scatter(Out& out, int row, std::ptrdiff_t first, int m, const R& r) {
  for (int l = 0; l < m; ++l)
    for (int j = 0; j < int(r.cols()); ++j)
      for (int i = 0; i < int(r.rows()); ++i) out(row + i + j * int(r.rows()), first + l) = r(i, j).lane(l);
}
template <class Out, class T, int W>
void scatter(Out& out, int row, std::ptrdiff_t first, int m, const Lanes<T, W>& r) {
  for (int l = 0; l < m; ++l) out(row, first + l) = r.lane(l);
}
}  // namespace detail
