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
KINSYNTH_SUPPORT_INLINE constexpr void reduce_quarter_turns(const V& x, V& shifted, V& r) noexcept {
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
//
// These parts give their results through references and are always
// inlined: a vector of 4 doubles returned by value from a function compiled
// without AVX changes the ABI (which GCC warns of), and the batch functions
// use them on such vectors in code compiled for AVX2 (wide_double below).
template <class V>
KINSYNTH_SUPPORT_INLINE constexpr void sin_kernel(const V& r, V& sin_r) noexcept {
  const V z = r * r;
  const V z2 = z * z;
  const V s12 = -1.66666666666666324348e-01 + z * 8.33333333332248946124e-03;
  const V s34 = -1.98412698298579493134e-04 + z * 2.75573137070700676789e-06;
  const V s56 = -2.50507602534068634195e-08 + z * 1.58969099521155010221e-10;
  sin_r = r + (r * z) * (s12 + z2 * s34 + (z2 * z2) * s56);
}
template <class V>
KINSYNTH_SUPPORT_INLINE constexpr void cos_kernel(const V& r, V& cos_r) noexcept {
  const V z = r * r;
  const V z2 = z * z;
  const V c12 = 4.16666666666666019037e-02 + z * -1.38888888888741095749e-03;
  const V c34 = 2.48015872894767294178e-05 + z * -2.75573143513906633035e-07;
  const V c56 = 2.08757232129817482790e-09 + z * -1.13596475577881948265e-11;
  const V half_z = 0.5 * z;
  const V w = 1.0 - half_z;
  cos_r = w + (((1.0 - w) - half_z) + z2 * (c12 + z2 * c34 + (z2 * z2) * c56));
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
  double sin_r = 0.0, cos_r = 0.0;
  detail::sin_kernel(r, sin_r);
  detail::cos_kernel(r, cos_r);
  // The quadrant n mod 4 swaps and negates the two.
  const bool swap = (n & 1) != 0;
  const double s_abs = swap ? cos_r : sin_r;
  const double c_abs = swap ? sin_r : cos_r;
  s = (n & 2) != 0 ? -s_abs : s_abs;
  c = ((n + 1) & 2) != 0 ? -c_abs : c_abs;
}

// The native vector of the batch functions: Lanes<T>::count poses' values
// of T in one (GCC's and Clang's vector extensions: 2 doubles with SSE2 or
// NEON, 4 with AVX; 4 floats), or T itself, one pose at a time, where the
// compiler has no vector extensions (or KINSYNTH_SUPPORT_NO_VECTORS is
// defined, which the tests use to check that path).
#if defined(__GNUC__) && defined(__has_builtin) && !defined(KINSYNTH_SUPPORT_NO_VECTORS)
#if __has_builtin(__builtin_shufflevector) && __has_builtin(__builtin_convertvector)
#define KINSYNTH_SUPPORT_LANES 1
#endif
#endif
template <class T>
struct Lanes {
  using type = T;
  static constexpr int count = 1;
};
#if defined(KINSYNTH_SUPPORT_LANES)
namespace detail {
using double_vector = native_double;  // support_frame.hpp
using float_vector = native_float;
inline constexpr int double_lanes = sizeof(double_vector) / sizeof(double);
typedef unsigned long long double_vector_bits __attribute__((vector_size(sizeof(double_vector))));
}  // namespace detail
template <>
struct Lanes<double> {
  using type = detail::double_vector;
  static constexpr int count = detail::double_lanes;
};
template <>
struct Lanes<float> {
  using type = detail::float_vector;
  static constexpr int count = sizeof(detail::float_vector) / sizeof(float);
};

namespace detail {
// sincos lane by lane on a vector of doubles V (Bits: a vector of as many
// 64-bit integers): the same values bit for bit (a test checks it),
// without the conversions to and from int. n's bits come from `shifted`,
// and the quadrant swaps and negates by bit masks. The compiler's
// vectorisation of the scalar loop converted n lane by lane and widened its
// masks; this took 0.83-0.97 of the time of each PUMA-560 function with
// SSE2 and 0.91-0.98 with AVX2 (one program, both versions interleaved).
template <class V, class Bits>
KINSYNTH_SUPPORT_INLINE void sincos_bits(const V& x, V& s, V& c) noexcept {
  V shifted, r, sin_r, cos_r;
  reduce_quarter_turns(x, shifted, r);
  sin_kernel(r, sin_r);
  cos_kernel(r, cos_r);
  Bits n, sin_bits, cos_bits;
  __builtin_memcpy(&n, &shifted, sizeof n);
  __builtin_memcpy(&sin_bits, &sin_r, sizeof sin_bits);
  __builtin_memcpy(&cos_bits, &cos_r, sizeof cos_bits);
  const Bits swap = -(n & 1u);  // all ones where n is odd
  Bits s_bits = (cos_bits & swap) | (sin_bits & ~swap);
  Bits c_bits = (sin_bits & swap) | (cos_bits & ~swap);
  s_bits ^= (n & 2u) << 62;         // the sign bit where n mod 4 is 2 or 3
  c_bits ^= ((n + 1u) & 2u) << 62;  // ... where it is 1 or 2
  __builtin_memcpy(&s, &s_bits, sizeof s);
  __builtin_memcpy(&c, &c_bits, sizeof c);
}
KINSYNTH_SUPPORT_INLINE void sincos_vector(const double_vector& x, double_vector& s, double_vector& c) noexcept {
  sincos_bits<double_vector, double_vector_bits>(x, s, c);
}
// For floats, in doubles as the scalar sincos<float> computes them (the
// same values bit for bit): as one vector of 4 doubles with AVX, else as
// two of 2 (a vector of 4 doubles without AVX changes the ABI of the
// polynomial's functions, which GCC warns of).
KINSYNTH_SUPPORT_INLINE void sincos_vector(const float_vector& x, float_vector& s, float_vector& c) noexcept {
#if defined(__AVX__)
  double_vector s_wide, c_wide;
  sincos_vector(__builtin_convertvector(x, double_vector), s_wide, c_wide);
  s = __builtin_convertvector(s_wide, float_vector);
  c = __builtin_convertvector(c_wide, float_vector);
#else
  typedef float float_pair __attribute__((vector_size(2 * sizeof(float))));
  const float_pair low = __builtin_shufflevector(x, x, 0, 1), high = __builtin_shufflevector(x, x, 2, 3);
  double_vector s_low, c_low, s_high, c_high;
  sincos_vector(__builtin_convertvector(low, double_vector), s_low, c_low);
  sincos_vector(__builtin_convertvector(high, double_vector), s_high, c_high);
  const float_pair s_low_f = __builtin_convertvector(s_low, float_pair);
  const float_pair s_high_f = __builtin_convertvector(s_high, float_pair);
  const float_pair c_low_f = __builtin_convertvector(c_low, float_pair);
  const float_pair c_high_f = __builtin_convertvector(c_high, float_pair);
  s = __builtin_shufflevector(s_low_f, s_high_f, 0, 1, 2, 3);
  c = __builtin_shufflevector(c_low_f, c_high_f, 0, 1, 2, 3);
#endif
}
}  // namespace detail
#endif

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
// Clang (detail::sincos_vector); otherwise the compiler vectorises the
// scalar loop, on local copies, so that no run-time overlap check is
// needed.
//
// That loop runs over a multiple of four angles (zeros past the last): GCC
// vectorises it four angles at a time, and a remainder would run scalar,
// with branches on the quadrant that cost more than the padding lanes. For
// the PUMA-560's 6 joints, prepared FK + joint Jacobian: 90 ns unpadded,
// 78 ns padded with SSE2; 78-84 and 72-74 ns with AVX2 (same run).
template <class T, int N>
KINSYNTH_SUPPORT_INLINE constexpr void sincos_all(const T (&x)[N], T (&s)[N], T (&c)[N]) noexcept {
#if defined(KINSYNTH_SUPPORT_LANES)
  if constexpr (std::is_same_v<T, double>) {
    if (!__builtin_is_constant_evaluated()) {
      // Zeros past the last angle, up to a whole number of vectors. (Here,
      // not in a function of its own, which GCC did not inline.)
      using V = Lanes<double>::type;
      constexpr int lanes = Lanes<double>::count, padded = (N + lanes - 1) / lanes * lanes;
      double angle[padded] = {}, sine[padded] = {}, cosine[padded] = {};
      for (int j = 0; j < N; ++j) angle[j] = x[j];
      for (int j = 0; j < padded; j += lanes) {
        // (Initialised: C++17 allows no uninitialised variable in a
        // constexpr function, which Clang reports; the stores overwrite it.)
        V angles{}, sines{}, cosines{};
        __builtin_memcpy(&angles, angle + j, sizeof angles);
        detail::sincos_vector(angles, sines, cosines);
        __builtin_memcpy(sine + j, &sines, sizeof sines);
        __builtin_memcpy(cosine + j, &cosines, sizeof cosines);
      }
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

// The sines and cosines of the joint angles of Lanes<T>::count poses, one
// lane vector per joint (V, a Lanes<T>::type): one copy of the polynomial
// for every batch function of a header, in a loop over the joints.
template <class V, int N>
void sincos_lanes(const V (&x)[N], V (&s)[N], V (&c)[N]) noexcept {
  for (int j = 0; j < N; ++j) {
    if constexpr (std::is_floating_point_v<V>) sincos(x[j], s[j], c[j]);
#if defined(KINSYNTH_SUPPORT_LANES)
    else
      detail::sincos_vector(x[j], s[j], c[j]);
#endif
  }
}

// Four lanes of doubles where the build targets plain x86-64 (SSE2, two
// lanes) and the processor running it has AVX2: the batch functions of a
// header then take the poses four at a time (`evaluate_batch_wide`), in code
// compiled for AVX2 within the same build. The processor is asked once per
// batch call (a load and a test). The wide code has no fused multiply-adds
// (target "avx2", not "fma"): each lane computes what the two-lane code
// computes, operation by operation, so a batch gives the same values bit
// for bit on either path, and on any machine (a test checks it). On the
// PUMA-560's batch FK + joint Jacobian this took 41-43 ns per pose to
// 21-22 ns (GCC 12, bench). With FMA too it took 19 ns, but its results
// would differ in the last bits from machine to machine. A build for AVX or
// later (-march=x86-64-v3) has four lanes natively and no second path;
// define KINSYNTH_SUPPORT_NO_DISPATCH to keep the two-lane code alone.
#if defined(KINSYNTH_SUPPORT_LANES) && defined(__x86_64__) && !defined(__AVX__) && \
    !defined(KINSYNTH_SUPPORT_NO_DISPATCH)
#define KINSYNTH_SUPPORT_WIDE_DISPATCH 1
// What a function of the wide path is compiled for; `flatten` inlines what
// it calls, so that the batch body is compiled for AVX2 too.
#define KINSYNTH_SUPPORT_WIDE_TARGET __attribute__((target("avx2"), flatten, noinline))
typedef double wide_double __attribute__((vector_size(32)));
namespace detail {
typedef unsigned long long wide_double_bits __attribute__((vector_size(32)));
}  // namespace detail

// Whether this processor runs the wide path (and its system saves the AVX
// registers, which the compiler's check includes).
inline bool wide_lanes_available() noexcept { return __builtin_cpu_supports("avx2"); }

// sincos_lanes on four lanes, itself compiled for AVX2: Clang's `flatten`
// inlines only the calls made directly in the function it marks.
template <int N>
__attribute__((target("avx2"))) void sincos_lanes(const wide_double (&x)[N], wide_double (&s)[N],
                                                  wide_double (&c)[N]) noexcept {
  for (int j = 0; j < N; ++j) detail::sincos_bits<wide_double, detail::wide_double_bits>(x[j], s[j], c[j]);
}
#endif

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
// pose by pose, output[i * N + e], as the single-pose functions do
// (pose_major, the default); or element by element, output[e * leading + i]
// with leading >= count, as the batch code holds its values, for a caller
// that is itself vectorised across poses (element_major(leading), the
// runtime's fold of J^T J). Two types, not one value: a batch function is
// compiled for the layout its caller names and holds the stores of that
// one only (with both, chosen at run time, a TU that uses every PUMA-560
// function took 1.3 times as long to compile).
struct PoseMajor {
  static constexpr bool by_element = false;
  constexpr int index(int pose, int element, int elements) const noexcept { return pose * elements + element; }
};
struct ElementMajor {
  static constexpr bool by_element = true;
  int leading;
  constexpr int index(int pose, int element, int /*elements*/) const noexcept { return element * leading + pose; }
};
template <class Layout>
inline constexpr bool is_batch_layout = std::is_same_v<Layout, PoseMajor> || std::is_same_v<Layout, ElementMajor>;
inline constexpr PoseMajor pose_major{};
constexpr ElementMajor element_major(int leading) noexcept { return ElementMajor{leading}; }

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

// Lane l of a lane vector (the value itself where a vector is one pose).
template <class V>
KINSYNTH_SUPPORT_INLINE auto lane(const V& v, int l) noexcept {
  if constexpr (std::is_floating_point_v<V>) {
    (void)l;
    return v;
  } else {
    return v[l];
  }
}

// first[0], first[stride], ... (one per lane) into a lane vector v of T: a
// joint's values in consecutive poses of a batch, of which `poses` are
// left (zeros in the lanes past the last). (Into a reference, not returned,
// for the reason the polynomial's parts above give.)
template <class V, class T>
KINSYNTH_SUPPORT_INLINE void gather(V& v, const T* first, int stride, int poses) noexcept {
  if constexpr (std::is_floating_point_v<V>) {
    (void)stride;
    (void)poses;
    v = *first;
  } else {
    constexpr int lanes = sizeof(V) / sizeof(T);
    v = V{};
    if (poses >= lanes) {
      for (int l = 0; l < lanes; ++l) v[l] = first[l * stride];
    } else {
      for (int l = 0; l < poses; ++l) v[l] = first[l * stride];
    }
  }
}

// Writes one output (Elements values per pose) of the poses start ..
// start + poses - 1 of a batch from lane vectors, one per element: element
// e of pose i at output[layout.index(i, e, Elements)]. Element by element,
// each vector is one contiguous store. Pose by pose, the values of 2 or 4
// consecutive elements are transposed in registers so that each pose's are
// one store: 2 elements of 2 poses by 2 shuffles, 4 of 4 poses by the 8
// shuffles of a 4 x 4 transpose. Computing outputs as vectors and writing
// them so, where the compute loop had stored them to a table that a copy
// then transposed, took the PUMA-560's batch FK + joint Jacobian from 55-72
// to 47-55 ns per pose (SSE2, one program, both versions interleaved).
//
// Count is the poses per vector: Lanes<T>::count, or 4 on the wide path.
// The last poses of a batch, fewer than a vector (poses < Count),
// are written whole to a table of the writer's own and copied from it to
// the output when the writer goes out of scope, so that the stores above
// need no other case (with one, a TU that uses every PUMA-560 function took
// 1.2 times as long to compile).
template <class T, int Elements, int Count, class Layout>
class LaneWriter {
  static constexpr int lanes = Count;
  static_assert(is_batch_layout<Layout>, "a batch layout is support::pose_major or support::element_major(leading)");

 public:
  LaneWriter(T* output, int start, int poses, Layout layout) noexcept
      : output_(output), start_(start), poses_(poses), layout_(layout), to_layout_(layout) {
    if (poses < lanes) {
      to_ = staged_;
      first_ = 0;
      if constexpr (Layout::by_element) to_layout_.leading = lanes;  // the table is one vector wide
    } else {
      to_ = output;
      first_ = start;
    }
  }
  LaneWriter(const LaneWriter&) = delete;
  LaneWriter& operator=(const LaneWriter&) = delete;
  ~LaneWriter() {
    if (poses_ < lanes) place_staged();
  }

  template <class V>
  KINSYNTH_SUPPORT_INLINE void put(int e, const V& a) noexcept {
    if constexpr (Layout::by_element) {
      store(to_ + e * to_layout_.leading + first_, a);
    } else {
      T* pose = to_ + first_ * Elements + e;
      for (int l = 0; l < lanes; ++l) pose[l * Elements] = lane(a, l);
    }
  }

  template <class V>
  KINSYNTH_SUPPORT_INLINE void put(int e, const V& a, const V& b) noexcept {
    if constexpr (Layout::by_element) {
      store(to_ + e * to_layout_.leading + first_, a);
      store(to_ + (e + 1) * to_layout_.leading + first_, b);
    } else if constexpr (lanes == 2) {
      store_pairs(to_ + first_ * Elements + e, a, b);
    } else if constexpr (lanes == 4) {
      T* pose = to_ + first_ * Elements + e;
      const V poses_01 = __builtin_shufflevector(a, b, 0, 4, 1, 5);  // a0 b0 a1 b1
      const V poses_23 = __builtin_shufflevector(a, b, 2, 6, 3, 7);  // a2 b2 a3 b3
      store_half(pose, poses_01, 0);
      store_half(pose + Elements, poses_01, 2);
      store_half(pose + 2 * Elements, poses_23, 0);
      store_half(pose + 3 * Elements, poses_23, 2);
    } else {
      T* pose = to_ + first_ * Elements + e;
      for (int l = 0; l < lanes; ++l) {
        pose[l * Elements] = lane(a, l);
        pose[l * Elements + 1] = lane(b, l);
      }
    }
  }

  template <class V>
  KINSYNTH_SUPPORT_INLINE void put(int e, const V& a, const V& b, const V& c, const V& d) noexcept {
    if constexpr (Layout::by_element) {
      store(to_ + e * to_layout_.leading + first_, a);
      store(to_ + (e + 1) * to_layout_.leading + first_, b);
      store(to_ + (e + 2) * to_layout_.leading + first_, c);
      store(to_ + (e + 3) * to_layout_.leading + first_, d);
    } else if constexpr (lanes == 2) {
      T* pose = to_ + first_ * Elements + e;
      store_pairs(pose, a, b);
      store_pairs(pose + 2, c, d);
    } else if constexpr (lanes == 4) {
      T* pose = to_ + first_ * Elements + e;
      const V t0 = __builtin_shufflevector(a, b, 0, 4, 2, 6);  // a0 b0 a2 b2
      const V t1 = __builtin_shufflevector(a, b, 1, 5, 3, 7);  // a1 b1 a3 b3
      const V t2 = __builtin_shufflevector(c, d, 0, 4, 2, 6);
      const V t3 = __builtin_shufflevector(c, d, 1, 5, 3, 7);
      const V pose_0 = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);  // a0 b0 c0 d0
      const V pose_1 = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
      const V pose_2 = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
      const V pose_3 = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
      store(pose, pose_0);
      store(pose + Elements, pose_1);
      store(pose + 2 * Elements, pose_2);
      store(pose + 3 * Elements, pose_3);
    } else {
      T* pose = to_ + first_ * Elements + e;
      for (int l = 0; l < lanes; ++l) {
        pose[l * Elements] = lane(a, l);
        pose[l * Elements + 1] = lane(b, l);
        pose[l * Elements + 2] = lane(c, l);
        pose[l * Elements + 3] = lane(d, l);
      }
    }
  }

  // The rotation vectors of the lanes' rotations R (row-major) as elements
  // e .. e + 2.
  template <class V>
  void put_rotation_vector(int e, const V (&R)[9]) noexcept {
    for (int l = 0; l < lanes; ++l) {
      T rotation[9], w[3];
      for (int i = 0; i < 9; ++i) rotation[i] = lane(R[i], l);
      rotation_vector(rotation, w);
      for (int i = 0; i < 3; ++i) {
        to_[to_layout_.index(first_ + l, e + i, Elements)] = w[i];
      }
    }
  }

 private:
#if defined(__GNUC__)
  __attribute__((noinline))
#endif
  void
  place_staged() const noexcept {
    for (int l = 0; l < poses_; ++l)
      for (int e = 0; e < Elements; ++e)
        output_[layout_.index(start_ + l, e, Elements)] = staged_[to_layout_.index(l, e, Elements)];
  }
  template <class V>
  KINSYNTH_SUPPORT_INLINE static void store(T* to, const V& v) noexcept {
    if constexpr (std::is_floating_point_v<V>)
      *to = v;
    else
      __builtin_memcpy(to, &v, sizeof v);
  }
  // Elements e and e + 1 of both poses of 2 lanes (a holds e, b e + 1).
  template <class V>
  KINSYNTH_SUPPORT_INLINE static void store_pairs(T* pose, const V& a, const V& b) noexcept {
    const V pose_0 = __builtin_shufflevector(a, b, 0, 2);  // a0 b0
    const V pose_1 = __builtin_shufflevector(a, b, 1, 3);  // a1 b1
    store(pose, pose_0);
    store(pose + Elements, pose_1);
  }
  // Lanes first and first + 1 of v.
  template <class V>
  KINSYNTH_SUPPORT_INLINE static void store_half(T* to, const V& v, int first) noexcept {
    __builtin_memcpy(to, reinterpret_cast<const T*>(&v) + first, 2 * sizeof(T));
  }

  T* output_;
  int start_;
  int poses_;
  Layout layout_;
  Layout to_layout_;  // layout_, or in staged_ the same one a vector wide
  T* to_;             // output_, or staged_ for the last poses
  int first_;         // the first pose's place in to_
  T staged_[lanes * Elements];
};

}  // namespace kinsynth::support
