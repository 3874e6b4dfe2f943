// What every header written by `kinsynth generate` shares: the selection of
// outputs of its evaluation functions, the frame recurrence of its
// single-pose kinematics (support_frame.hpp), the polynomial sine and cosine
// of the batch functions, the rotation vector of a pose measurement and the
// operation counts the headers state. Standard library only (no Eigen), C++17;
// with GCC and Clang not even <cmath> (support::math).
#pragma once

#include <type_traits>
#if !defined(__GNUC__)
#include <cmath>
#endif

#include "support_frame.hpp"  // beside this header

namespace kinsynth::support {

// The library's sine, cosine, square root and arctangent for float, double
// and long double, the ones the headers call where they do not use the
// polynomial below; a call `sin(x)` after `using math::sin` finds them, and
// an automatic-differentiation scalar's own by argument-dependent lookup.
// With GCC and Clang, as the compiler's built-ins: the same library
// functions, without <cmath>, whose parse took an eighth of the compile time
// of a TU using every function of a header (GCC 12, -O2).
namespace math {
#if defined(__GNUC__)
inline float sin(float x) noexcept { return __builtin_sinf(x); }
inline double sin(double x) noexcept { return __builtin_sin(x); }
inline long double sin(long double x) noexcept { return __builtin_sinl(x); }
inline float cos(float x) noexcept { return __builtin_cosf(x); }
inline double cos(double x) noexcept { return __builtin_cos(x); }
inline long double cos(long double x) noexcept { return __builtin_cosl(x); }
inline float sqrt(float x) noexcept { return __builtin_sqrtf(x); }
inline double sqrt(double x) noexcept { return __builtin_sqrt(x); }
inline long double sqrt(long double x) noexcept { return __builtin_sqrtl(x); }
inline float atan2(float y, float x) noexcept { return __builtin_atan2f(y, x); }
inline double atan2(double y, double x) noexcept { return __builtin_atan2(y, x); }
inline long double atan2(long double y, long double x) noexcept { return __builtin_atan2l(y, x); }
#else
using std::atan2;
using std::cos;
using std::sin;
using std::sqrt;
#endif
}  // namespace math

// The outputs one evaluation computes, as a compile-time mask: each
// generated header has one single-pose and one batch evaluation function
// templated on it, and its public functions choose the mask. Within the
// mask, a nullptr output is skipped.
enum Output : unsigned {
  pose = 1u,            // end-frame rotation and tool point
  joint_jacobian = 2u,  // J_pose_q
  measurement = 4u,     // g
  identification = 8u,  // J_g_params, the identification Jacobian
  flange = 16u,         // end-frame rotation and origin (the flange, without the tool point)
};

// The outputs of one pose evaluation, which forward_kinematics, flange_pose
// and measure without its Jacobian share: the flange and the measurement are
// values the pose's evaluation computes anyway, so a header instantiates
// that evaluation once for the three instead of once each.
inline constexpr unsigned pose_outputs = pose | flange | measurement;

// Operations of one evaluation as the generator counted them: sine and
// cosine evaluations (for float and double, the polynomial below, in one
// loop over a pose's joints or a block's), multiplications, and additions
// (with subtractions and negations).
struct OperationCount {
  int sin_cos;
  int multiplications;
  int additions;
};

namespace detail {
// The parts of sincos below, for a double or a vector of doubles (V): the
// reduction x = n pi/2 + r with |r| <= pi/4, n the nearest integer to
// x 2/pi with ties to even (adding 1.5 * 2^52 rounds the fraction away,
// and leaves n in the sum's low mantissa bits: `shifted`), Cody-Waite with
// a two-part pi/2; then the minimax polynomials of fdlibm's kernels on r.
template <class V>
constexpr void reduce_quarter_turns(const V& x, V& shifted, V& r) noexcept {
  constexpr double two_over_pi = 0.63661977236758134308;
  constexpr double pi_over_2_high = 1.57079632673412561417e+00;  // 33 bits: n * high is exact
  constexpr double pi_over_2_low = 6.07710050650619224932e-11;
  constexpr double shifter = 6755399441055744.0;  // 1.5 * 2^52
  shifted = x * two_over_pi + shifter;
  const V nd = shifted - shifter;
  r = (x - nd * pi_over_2_high) - nd * pi_over_2_low;
}
// Both polynomials by Estrin's scheme (pairs of coefficients, then pairs
// of pairs by z^2 and z^4): its chain of dependent operations is half as
// long as Horner's, so that more of a loop's polynomials run at once. The
// PUMA-560's batch FK + joint Jacobian took 0.96 of the time it took with
// Horner's (SSE2), its batch FK 0.92-0.96 (SSE2, AVX2), with the same
// accuracy (1 ulp from std::sin and std::cos over |x| < 100).
template <class V>
constexpr V sin_kernel(const V& r) noexcept {
  const V z = r * r;
  const V z2 = z * z;
  const V s12 = -1.66666666666666324348e-01 + z * 8.33333333332248946124e-03;
  const V s34 = -1.98412698298579493134e-04 + z * 2.75573137070700676789e-06;
  const V s56 = -2.50507602534068634195e-08 + z * 1.58969099521155010221e-10;
  return r + (r * z) * (s12 + z2 * s34 + (z2 * z2) * s56);
}
template <class V>
constexpr V cos_kernel(const V& r) noexcept {
  const V z = r * r;
  const V z2 = z * z;
  const V c12 = 4.16666666666666019037e-02 + z * -1.38888888888741095749e-03;
  const V c34 = 2.48015872894767294178e-05 + z * -2.75573143513906633035e-07;
  const V c56 = 2.08757232129817482790e-09 + z * -1.13596475577881948265e-11;
  const V half_z = 0.5 * z;
  const V w = 1.0 - half_z;
  return w + (((1.0 - w) - half_z) + z2 * (c12 + z2 * c34 + (z2 * z2) * c56));
}
}  // namespace detail

// sin(x) and cos(x) without a library call, so that a loop over poses
// vectorises and a constant expression can use it: the reduction and
// polynomials above. Within 2 units in the last place of std::sin/std::cos
// for |x| < 1e5, which the generator's tests check.
constexpr void sincos(double x, double& s, double& c) noexcept {
  constexpr double shifter = 6755399441055744.0;
  double shifted = 0.0, r = 0.0;
  detail::reduce_quarter_turns(x, shifted, r);
  const int n = static_cast<int>(shifted - shifter);
  const double sin_r = detail::sin_kernel(r);
  const double cos_r = detail::cos_kernel(r);
  // The quadrant n mod 4 swaps and negates the two.
  const bool swap = (n & 1) != 0;
  const double s_abs = swap ? cos_r : sin_r;
  const double c_abs = swap ? sin_r : cos_r;
  s = (n & 2) != 0 ? -s_abs : s_abs;
  c = ((n + 1) & 2) != 0 ? -c_abs : c_abs;
}

namespace detail {
#if defined(__GNUC__) && defined(__SSE2__)
#define KINSYNTH_SUPPORT_LANE_SINCOS 1
// sincos on a native vector of doubles, for the loops of sincos_all and
// sincos_rows: the same values bit for bit (a test checks it), without the
// conversions to and from int. n's bits come from `shifted`, and the
// quadrant swaps and negates by bit masks. The compiler's vectorisation of
// the scalar loop converted n lane by lane and widened its masks; this
// took 0.83-0.97 of the time of each PUMA-560 function with SSE2 and
// 0.91-0.98 with AVX2 (one program, both versions interleaved).
#if defined(__AVX__)
inline constexpr int sincos_lanes = 4;
#else
inline constexpr int sincos_lanes = 2;
#endif
typedef double sincos_values __attribute__((vector_size(sincos_lanes * sizeof(double))));
typedef unsigned long long sincos_bits __attribute__((vector_size(sincos_lanes * sizeof(double))));

inline void sincos_lanes_of(const double* x_in, double* s_out, double* c_out) noexcept {
  sincos_values x, shifted, r;
  __builtin_memcpy(&x, x_in, sizeof x);
  reduce_quarter_turns(x, shifted, r);
  const sincos_values sin_r = sin_kernel(r), cos_r = cos_kernel(r);
  sincos_bits n, sin_bits, cos_bits;
  __builtin_memcpy(&n, &shifted, sizeof n);
  __builtin_memcpy(&sin_bits, &sin_r, sizeof sin_bits);
  __builtin_memcpy(&cos_bits, &cos_r, sizeof cos_bits);
  const sincos_bits swap = -(n & 1u);  // all ones where n is odd
  sincos_bits s_bits = (cos_bits & swap) | (sin_bits & ~swap);
  sincos_bits c_bits = (sin_bits & swap) | (cos_bits & ~swap);
  s_bits ^= (n & 2u) << 62;         // the sign bit where n mod 4 is 2 or 3
  c_bits ^= ((n + 1u) & 2u) << 62;  // ... where it is 1 or 2
  __builtin_memcpy(s_out, &s_bits, sizeof s_bits);
  __builtin_memcpy(c_out, &c_bits, sizeof c_bits);
}
#endif
}  // namespace detail

template <class T>
constexpr void sincos(T x, T& s, T& c) noexcept {
  double s_double = 0.0, c_double = 0.0;
  sincos(static_cast<double>(x), s_double, c_double);
  s = static_cast<T>(s_double);
  c = static_cast<T>(c_double);
}

// The sines and cosines of one pose's joint angles: for float and double
// one loop of the polynomial above over all of them, vectorised (the
// library would make two calls per angle, each with its own range
// reduction); for an automatic-differentiation scalar the library's, found
// by argument-dependent lookup. Doubles go by native vectors with GCC and
// Clang (detail::sincos_lanes_of); otherwise the compiler vectorises the
// scalar loop, on local copies, as in sincos_rows, so that no run-time
// overlap check is needed.
//
// That loop runs over a multiple of four angles (zeros past the last): GCC
// vectorises it four angles at a time, and a remainder would run scalar,
// with branches on the quadrant that cost more than the padding lanes. For
// the PUMA-560's 6 joints, prepared FK + joint Jacobian: 90 ns unpadded,
// 78 ns padded with SSE2; 78-84 and 72-74 ns with AVX2 (same run).
template <class T, int N>
constexpr void sincos_all(const T (&x)[N], T (&s)[N], T (&c)[N]) noexcept {
#if defined(KINSYNTH_SUPPORT_LANE_SINCOS)
  if constexpr (std::is_same_v<T, double>) {
    if (!__builtin_is_constant_evaluated()) {
      // Zeros past the last angle, up to a whole number of vectors. (Here,
      // not in a function of its own, which GCC did not inline.)
      constexpr int lanes = detail::sincos_lanes, padded = (N + lanes - 1) / lanes * lanes;
      double angle[padded] = {}, sine[padded] = {}, cosine[padded] = {};
      for (int j = 0; j < N; ++j) angle[j] = x[j];
      for (int j = 0; j < padded; j += lanes) detail::sincos_lanes_of(angle + j, sine + j, cosine + j);
      for (int j = 0; j < N; ++j) {
        s[j] = sine[j];
        c[j] = cosine[j];
      }
      return;
    }
  }
#endif
  if constexpr (std::is_floating_point_v<T>) {
    constexpr int padded = (N + 3) / 4 * 4;
    T angle[padded] = {}, sine[padded] = {}, cosine[padded] = {};
    for (int j = 0; j < N; ++j) angle[j] = x[j];
    for (int j = 0; j < padded; ++j) sincos(angle[j], sine[j], cosine[j]);
    for (int j = 0; j < N; ++j) {
      s[j] = sine[j];
      c[j] = cosine[j];
    }
  } else {
    using math::cos;
    using math::sin;
    for (int j = 0; j < N; ++j) {
      s[j] = sin(x[j]);
      c[j] = cos(x[j]);
    }
  }
}

// The sines and cosines of a table of angles (the joint angles of a block of
// poses, one row per joint), with one copy of the polynomial for every batch
// function of a header. Doubles go by native vectors (detail::sincos_lanes_of)
// straight from and to the tables: that needs no vectorisation, so no copies
// (the PUMA-560's batch functions 0.96-0.99 of the time with them).
// Otherwise one loop over all angles, which the compiler vectorises, on
// local copies, so that it knows the tables apart and vectorises without
// run-time overlap checks (GCC's -O2 does not vectorise a loop that needs
// them).
template <class T, int Rows, int Block>
void sincos_rows(const T (&x)[Rows][Block], T (&s)[Rows][Block], T (&c)[Rows][Block]) noexcept {
#if defined(KINSYNTH_SUPPORT_LANE_SINCOS)
  if constexpr (std::is_same_v<T, double> && Block % detail::sincos_lanes == 0) {
    for (int j = 0; j < Rows; ++j)
      for (int k = 0; k < Block; k += detail::sincos_lanes) detail::sincos_lanes_of(x[j] + k, s[j] + k, c[j] + k);
    return;
  }
#endif
  T angle[Rows][Block], sine[Rows][Block], cosine[Rows][Block];
  for (int j = 0; j < Rows; ++j)
    for (int k = 0; k < Block; ++k) angle[j][k] = x[j][k];
  for (int j = 0; j < Rows; ++j)
    for (int k = 0; k < Block; ++k) sincos(angle[j][k], sine[j][k], cosine[j][k]);
  // Two loops, each with one stream of stores, which the compiler copies
  // with vector moves (one loop storing to both tables went element by
  // element: the tables might overlap).
  for (int j = 0; j < Rows; ++j)
    for (int k = 0; k < Block; ++k) s[j][k] = sine[j][k];
  for (int j = 0; j < Rows; ++j)
    for (int k = 0; k < Block; ++k) c[j][k] = cosine[j][k];
}

// How a generated `prepare` takes the sines and cosines of parameter
// angles: from the library (found by argument-dependent lookup, so that an
// automatic-differentiation scalar works), or from the polynomial above,
// which is usable in constant expressions (the headers' prepared_model_parameters).
struct LibrarySinCos {
  template <class T>
  void operator()(const T& x, T& s, T& c) const noexcept {
    using math::cos;
    using math::sin;
    s = sin(x);
    c = cos(x);
  }
};
struct PolynomialSinCos {
  template <class T>
  constexpr void operator()(const T& x, T& s, T& c) const noexcept {
    sincos(x, s, c);
  }
};

// Where a batch function writes element e (of N) of pose i of an output:
// pose by pose, output[i * N + e], as the single-pose functions do (the
// default); or element by element, output[e * leading + i] with leading >=
// count, as the batch code holds its values, for a caller that is itself
// vectorised across poses (the runtime's fold of J^T J).
struct BatchLayout {
  int leading = 0;  // 0: pose by pose

  constexpr int index(int pose, int element, int elements) const noexcept {
    return leading == 0 ? pose * elements + element : element * leading + pose;
  }
};
inline constexpr BatchLayout pose_major{};
constexpr BatchLayout element_major(int leading) noexcept { return BatchLayout{leading}; }

namespace detail {

// Pose by pose, a full block's copy is a transpose of out[row][k]. With
// GCC's and Clang's vector extensions, where a native vector holds 4
// values (floats, or doubles with AVX), it goes 4 rows by 4 poses at a
// time: 4 vector loads, the 8 shuffles of a 4 x 4 transpose and 4 vector
// stores, where element by element it takes 16 scalar loads and stores
// (with AVX, the PUMA-560's joint Jacobian and rotation copied 2.4 times as
// fast). Where a native vector holds 2 doubles (SSE2), it goes 2 rows by 2
// poses: 2 loads, 2 shuffles and 2 stores where element by element it takes
// 4 of each (the PUMA-560's batch FK + joint Jacobian and measure_batch
// 0.93-0.96 of the time element by element at -O2 and -O3; one program,
// both versions interleaved).
#if defined(__GNUC__) && defined(__has_builtin)
#if __has_builtin(__builtin_shufflevector)
#define KINSYNTH_SUPPORT_VECTOR_TRANSPOSE 1
typedef double double_lanes __attribute__((vector_size(32)));
typedef double double_pair __attribute__((vector_size(16)));
typedef float float_lanes __attribute__((vector_size(16)));
template <class T>
struct Lanes;
template <>
struct Lanes<double> {
  using type = double_lanes;
#if defined(__AVX__)
  static constexpr bool native = true;
#else
  static constexpr bool native = false;
#endif
};
template <>
struct Lanes<float> {
  using type = float_lanes;
  static constexpr bool native = true;
};

// Copies rows rows[e] .. rows[e + 3] of a full block to elements e .. e + 3
// of each pose (pose k at first + k * elements), for e = 0, 4, ... while 4
// rows remain; returns the first element not copied.
template <class T, int Block, int N>
int copy_full_block_transposed(const T (*out)[Block], const int (&rows)[N], T* first, int elements) noexcept {
  using V = typename Lanes<T>::type;
  constexpr int W = 4;
  static_assert(sizeof(V) == W * sizeof(T) && Block % W == 0, "a block is a whole number of vectors of 4");
  int e = 0;
  for (; e + W <= N; e += W) {
    for (int k = 0; k < Block; k += W) {
      T* pose = first + k * elements + e;  // pose k of the block, element e
      // Named vectors, not arrays: GCC keeps an array of vectors in memory.
      V a, b, c, d;
      __builtin_memcpy(&a, out[rows[e]] + k, sizeof(V));
      __builtin_memcpy(&b, out[rows[e + 1]] + k, sizeof(V));
      __builtin_memcpy(&c, out[rows[e + 2]] + k, sizeof(V));
      __builtin_memcpy(&d, out[rows[e + 3]] + k, sizeof(V));
      const V t0 = __builtin_shufflevector(a, b, 0, 4, 2, 6);  // a0 b0 a2 b2
      const V t1 = __builtin_shufflevector(a, b, 1, 5, 3, 7);  // a1 b1 a3 b3
      const V t2 = __builtin_shufflevector(c, d, 0, 4, 2, 6);
      const V t3 = __builtin_shufflevector(c, d, 1, 5, 3, 7);
      const V o0 = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);  // a0 b0 c0 d0
      const V o1 = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
      const V o2 = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
      const V o3 = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
      __builtin_memcpy(pose, &o0, sizeof(V));
      __builtin_memcpy(pose + elements, &o1, sizeof(V));
      __builtin_memcpy(pose + 2 * elements, &o2, sizeof(V));
      __builtin_memcpy(pose + 3 * elements, &o3, sizeof(V));
    }
  }
  return e;
}

// The same 2 rows by 2 poses, for doubles where a native vector holds 2.
template <int Block, int N>
int copy_full_block_transposed_pairs(const double (*out)[Block], const int (&rows)[N], double* first,
                                     int elements) noexcept {
  using V = double_pair;
  static_assert(Block % 2 == 0, "a block is a whole number of pairs");
  int e = 0;
  for (; e + 2 <= N; e += 2) {
    const double* row0 = out[rows[e]];
    const double* row1 = out[rows[e + 1]];
    for (int k = 0; k < Block; k += 2) {
      double* pose = first + k * elements + e;  // pose k of the block, element e
      V a, b;
      __builtin_memcpy(&a, row0 + k, sizeof(V));
      __builtin_memcpy(&b, row1 + k, sizeof(V));
      const V even = __builtin_shufflevector(a, b, 0, 2);  // a0 b0
      const V odd = __builtin_shufflevector(a, b, 1, 3);   // a1 b1
      __builtin_memcpy(pose, &even, sizeof(V));
      __builtin_memcpy(pose + elements, &odd, sizeof(V));
    }
  }
  return e;
}
#endif
#endif

}  // namespace detail

// Batch code keeps output value r of pose k of a block in out[r][k]; this
// copies elements 0 .. N - 1 of an output of `elements` per pose (N <
// elements where the rest is computed pose by pose) for the block's poses,
// which are poses start .. start + poses - 1 of the call: element e of block
// pose k, from row rows[e], to output[layout.index(start + k, e, elements)].
// Each row is read contiguously, as the vector stores that wrote it. Pose by
// pose, a full block goes four rows at a time: as a vector transpose where
// that is faster (above), else so that the compiler can write a pose's four
// consecutive elements with one store; element by element, a row is written
// contiguously.
template <class T, int Block, int N>
void copy_rows(const T (*out)[Block], int start, int poses, const int (&rows)[N], T* output, int elements,
               BatchLayout layout) noexcept {
  if (layout.leading != 0) {
    // A full block with the trip count known, which the compiler copies
    // with vector moves (with a run-time count it calls a string move,
    // whose start-up costs more than 8 elements).
    for (int e = 0; e < N; ++e) {
      const T* row = out[rows[e]];
      T* element = output + e * layout.leading + start;
      if (poses == Block)
        for (int k = 0; k < Block; ++k) element[k] = row[k];
      else
        for (int k = 0; k < poses; ++k) element[k] = row[k];
    }
    return;
  }
  T* first = output + start * elements;
  int e = 0;
  if (poses == Block) {
#if defined(KINSYNTH_SUPPORT_VECTOR_TRANSPOSE)
    if constexpr (detail::Lanes<T>::native)
      e = detail::copy_full_block_transposed(out, rows, first, elements);
    else if constexpr (std::is_same_v<T, double>)
      e = detail::copy_full_block_transposed_pairs(out, rows, first, elements);
#endif
    for (; e + 4 <= N; e += 4) {
      const T* row0 = out[rows[e]];
      const T* row1 = out[rows[e + 1]];
      const T* row2 = out[rows[e + 2]];
      const T* row3 = out[rows[e + 3]];
      for (int k = 0; k < Block; ++k) {
        T* pose = first + k * elements + e;
        pose[0] = row0[k];
        pose[1] = row1[k];
        pose[2] = row2[k];
        pose[3] = row3[k];
      }
    }
  }
  for (; e < N; ++e) {
    const T* row = out[rows[e]];
    for (int k = 0; k < poses; ++k) first[k * elements + e] = row[k];
  }
}

// The rotation vector (axis times angle, angle in [0, pi]) of a row-major
// rotation matrix. Near pi the axis comes from the symmetric part, where
// the antisymmetric part vanishes.
template <class T>
void rotation_vector(const T* R, T* w) noexcept {
  using math::atan2;
  using math::sqrt;
  const T half = T(0.5);
  const T cos_angle = (R[0] + R[4] + R[8] - T(1)) * half;
  const T v[3] = {(R[7] - R[5]) * half, (R[2] - R[6]) * half, (R[3] - R[1]) * half};
  const T sin_angle = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  const T angle = atan2(sin_angle, cos_angle);
  if (cos_angle > T(-0.5)) {
    // angle / sin(angle) -> 1 + angle^2 / 6 as the angle vanishes.
    const T scale = sin_angle > T(1e-6) ? angle / sin_angle : T(1) + angle * angle / T(6);
    for (int i = 0; i < 3; ++i) w[i] = v[i] * scale;
    return;
  }
  // R + R^T = 2 cos I + 2 (1 - cos) a a^T: take the largest diagonal entry.
  const T one_minus_cos = T(1) - cos_angle;
  int k = 0;
  if (R[4] > R[0]) k = 1;
  if (R[8] > R[3 * k + k]) k = 2;
  T axis[3];
  axis[k] = sqrt((R[3 * k + k] - cos_angle) / one_minus_cos);
  for (int i = 0; i < 3; ++i)
    if (i != k) axis[i] = (R[3 * i + k] + R[3 * k + i]) * half / (one_minus_cos * axis[k]);
  // The sign that matches the antisymmetric part (sin(angle) * axis).
  const T along = axis[0] * v[0] + axis[1] * v[1] + axis[2] * v[2];
  const T sign = along < T(0) ? T(-1) : T(1);
  for (int i = 0; i < 3; ++i) w[i] = sign * angle * axis[i];
}

}  // namespace kinsynth::support
