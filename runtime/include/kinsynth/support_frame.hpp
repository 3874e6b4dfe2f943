// The frame recurrence of a generated header's single-pose functions when
// they are written frame by frame: a frame as its three axes and its origin
// in the base frame, each a Column of three components, turned and moved
// one elementary factor at a time, and the Jacobian columns from the axes
// and origins it passes. Included by generated_support.hpp; standard
// library only, C++17.
//
// Each factor transforms the three rows of a frame alike, so a Column
// keeps its three components in one vector where GCC's and Clang's vector
// extensions give one: four doubles with AVX (one operation per column of
// a factor), two doubles and a scalar without (two), four floats. Any
// other scalar (automatic differentiation) keeps three separate
// components. Measured on the PUMA-560's prepared FK + joint Jacobian
// against the same chain written element by element, in one program: 20 %
// less time with SSE2, 26 % less with AVX2.
#pragma once

#include <type_traits>

// The small helpers that every generated function calls many times are
// always inlined: left to GCC's heuristics, a TU that instantiates many
// functions (the bench's, with three headers) reaches its inline-unit-growth
// limit and calls them out of line, which took the PUMA-560's prepared
// FK + joint Jacobian from 62 to 131 ns.
#if defined(__GNUC__)
#define KINSYNTH_SUPPORT_INLINE __attribute__((always_inline)) inline
#else
#define KINSYNTH_SUPPORT_INLINE inline
#endif

namespace kinsynth::support {

// Three components with the arithmetic the recurrence needs: a * x + b * y
// and a * x - b * y, x - y and -x. Usable in constant expressions (prepare()).
template <class T>
struct Components {
  T v[3];

  constexpr T operator[](int r) const noexcept { return v[r]; }
  static constexpr Components make(const T& x, const T& y, const T& z) noexcept { return {{x, y, z}}; }
  friend constexpr Components scaled_sum(const T& a, const Components& x, const T& b, const Components& y) noexcept {
    return {{a * x.v[0] + b * y.v[0], a * x.v[1] + b * y.v[1], a * x.v[2] + b * y.v[2]}};
  }
  friend constexpr Components scaled_difference(const T& a, const Components& x, const T& b,
                                                const Components& y) noexcept {
    return {{a * x.v[0] - b * y.v[0], a * x.v[1] - b * y.v[1], a * x.v[2] - b * y.v[2]}};
  }
  friend constexpr Components plus_scaled(const Components& x, const T& b, const Components& y) noexcept {
    return {{x.v[0] + b * y.v[0], x.v[1] + b * y.v[1], x.v[2] + b * y.v[2]}};
  }
  friend constexpr Components operator-(const Components& x, const Components& y) noexcept {
    return {{x.v[0] - y.v[0], x.v[1] - y.v[1], x.v[2] - y.v[2]}};
  }
  friend constexpr Components operator-(const Components& x) noexcept { return {{-x.v[0], -x.v[1], -x.v[2]}}; }
};

namespace detail {
// Whether a column type has a cross product of its own (on its lanes).
template <class C>
inline constexpr bool has_lane_cross = false;
}  // namespace detail

// The column type of T's frames: Components, or a vector below.
template <class T, class Enable = void>
struct ColumnOf {
  using type = Components<T>;
};
template <class T>
using Column = typename ColumnOf<T>::type;

#if defined(__GNUC__)
namespace detail {
// The native vectors of doubles and floats (GCC's and Clang's vector
// extensions), which a frame's columns use here and the batch functions'
// poses in generated_support.hpp.
#if defined(__AVX__)
typedef double native_double __attribute__((vector_size(32)));
#define KINSYNTH_SUPPORT_COLUMN_DOUBLE_LANES 4
#else
typedef double native_double __attribute__((vector_size(16)));
#define KINSYNTH_SUPPORT_COLUMN_DOUBLE_LANES 2
#endif
typedef float native_float __attribute__((vector_size(16)));
#if defined(__has_builtin)
#if __has_builtin(__builtin_shufflevector)
#define KINSYNTH_SUPPORT_LANE_SHUFFLE 1
#endif
#endif

// Four lanes hold the three components (and a zero).
template <class T>
struct FourLanes {
  using V = std::conditional_t<std::is_same_v<T, float>, native_float, native_double>;
  V v;

  T operator[](int r) const noexcept { return v[r]; }
  static FourLanes make(T x, T y, T z) noexcept { return {V{x, y, z, T(0)}}; }
  friend FourLanes scaled_sum(T a, const FourLanes& x, T b, const FourLanes& y) noexcept { return {a * x.v + b * y.v}; }
  friend FourLanes scaled_difference(T a, const FourLanes& x, T b, const FourLanes& y) noexcept {
    return {a * x.v - b * y.v};
  }
  friend FourLanes plus_scaled(const FourLanes& x, T b, const FourLanes& y) noexcept { return {x.v + b * y.v}; }
  friend FourLanes operator-(const FourLanes& x, const FourLanes& y) noexcept { return {x.v - y.v}; }
  friend FourLanes operator-(const FourLanes& x) noexcept { return {-x.v}; }
#if defined(KINSYNTH_SUPPORT_LANE_SHUFFLE)
  // x y' - y x' from the components rotated by one and by two lanes.
  friend FourLanes cross(const FourLanes& x, const FourLanes& y) noexcept {
    const V x1 = __builtin_shufflevector(x.v, x.v, 1, 2, 0, 3), x2 = __builtin_shufflevector(x.v, x.v, 2, 0, 1, 3);
    const V y1 = __builtin_shufflevector(y.v, y.v, 1, 2, 0, 3), y2 = __builtin_shufflevector(y.v, y.v, 2, 0, 1, 3);
    return {x1 * y2 - x2 * y1};
  }
#endif
};
#if defined(KINSYNTH_SUPPORT_LANE_SHUFFLE)
template <class T>
inline constexpr bool has_lane_cross<FourLanes<T>> = true;
#endif

// Two lanes hold the first two components, a scalar the third. (A vector
// of four doubles, which the compiler splits into two of two, measured 3
// times as slow: its components went through memory.)
struct TwoLanesAndOne {
  native_double xy;
  double z;

  double operator[](int r) const noexcept { return r == 2 ? z : xy[r]; }
  static TwoLanesAndOne make(double x, double y, double z) noexcept { return {native_double{x, y}, z}; }
  friend TwoLanesAndOne scaled_sum(double a, const TwoLanesAndOne& x, double b, const TwoLanesAndOne& y) noexcept {
    return {a * x.xy + b * y.xy, a * x.z + b * y.z};
  }
  friend TwoLanesAndOne scaled_difference(double a, const TwoLanesAndOne& x, double b,
                                          const TwoLanesAndOne& y) noexcept {
    return {a * x.xy - b * y.xy, a * x.z - b * y.z};
  }
  friend TwoLanesAndOne plus_scaled(const TwoLanesAndOne& x, double b, const TwoLanesAndOne& y) noexcept {
    return {x.xy + b * y.xy, x.z + b * y.z};
  }
  friend TwoLanesAndOne operator-(const TwoLanesAndOne& x, const TwoLanesAndOne& y) noexcept {
    return {x.xy - y.xy, x.z - y.z};
  }
  friend TwoLanesAndOne operator-(const TwoLanesAndOne& x) noexcept { return {-x.xy, -x.z}; }
};
}  // namespace detail

template <>
struct ColumnOf<float> {
  using type = detail::FourLanes<float>;
};
template <>
struct ColumnOf<double> {
#if KINSYNTH_SUPPORT_COLUMN_DOUBLE_LANES == 4
  using type = detail::FourLanes<double>;
#else
  using type = detail::TwoLanesAndOne;
#endif
};
#undef KINSYNTH_SUPPORT_COLUMN_DOUBLE_LANES
#undef KINSYNTH_SUPPORT_LANE_SHUFFLE
#endif

// x × y. On four lanes with shuffles (FourLanes' own cross); otherwise
// component by component.
template <class C>
KINSYNTH_SUPPORT_INLINE C cross(const C& x, const C& y) noexcept {
  return C::make(x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]);
}

// A frame: its axes (the columns of its rotation) and its origin.
template <class T, class C = Column<T>>
struct Frame {
  C axis[3];
  C origin;
};

template <class T, class C = Column<T>>
constexpr Frame<T, C> identity_frame() noexcept {
  const T zero(0), one(1);
  return {{C::make(one, zero, zero), C::make(zero, one, zero), C::make(zero, zero, one)}, C::make(zero, zero, zero)};
}

// The frame of a rotation by an angle of cosine c and sine s about the
// base frame's axis Axis: identity_frame() turned, without its arithmetic.
template <int Axis, class T>
KINSYNTH_SUPPORT_INLINE Frame<T> rotation_frame(const T& c, const T& s) noexcept {
  constexpr int i = (Axis + 1) % 3, j = (Axis + 2) % 3;
  Frame<T> f = identity_frame<T>();
  T turned_i[3] = {T(0), T(0), T(0)}, turned_j[3] = {T(0), T(0), T(0)};
  turned_i[i] = c, turned_i[j] = s;
  turned_j[i] = -s, turned_j[j] = c;
  f.axis[i] = Column<T>::make(turned_i[0], turned_i[1], turned_i[2]);
  f.axis[j] = Column<T>::make(turned_j[0], turned_j[1], turned_j[2]);
  return f;
}

// F = F * Rot_Axis(angle), c and s its cosine and sine: the axes i = Axis+1
// and j = Axis+2 (mod 3) turn, i' = c i + s j, j' = c j - s i.
template <int Axis, class T, class C>
KINSYNTH_SUPPORT_INLINE constexpr void rotate(Frame<T, C>& f, const T& c, const T& s) noexcept {
  constexpr int i = (Axis + 1) % 3, j = (Axis + 2) % 3;
  const C turned_i = scaled_sum(c, f.axis[i], s, f.axis[j]);
  f.axis[j] = scaled_difference(c, f.axis[j], s, f.axis[i]);
  f.axis[i] = turned_i;
}

// F = F * Rot_Axis(quarters * 90 degrees), quarters 1, 2 or 3: the same
// without multiplications (cosine and sine 0 or +-1).
template <int Axis, int Quarters, class T, class C>
KINSYNTH_SUPPORT_INLINE constexpr void rotate_quarters(Frame<T, C>& f) noexcept {
  static_assert(Quarters >= 1 && Quarters <= 3, "1, 2 or 3 quarter turns");
  constexpr int i = (Axis + 1) % 3, j = (Axis + 2) % 3;
  const C old_i = f.axis[i];
  if constexpr (Quarters == 1) {
    f.axis[i] = f.axis[j], f.axis[j] = -old_i;
  } else if constexpr (Quarters == 2) {
    f.axis[i] = -old_i, f.axis[j] = -f.axis[j];
  } else {
    f.axis[i] = -f.axis[j], f.axis[j] = old_i;
  }
}

// The point moved by d along a unit axis.
template <class T, class C>
KINSYNTH_SUPPORT_INLINE constexpr void move_along(C& point, const C& axis, const T& d) noexcept {
  point = plus_scaled(point, d, axis);
}

// F = F * Trans_Axis(d): the origin moves along the frame's axis.
template <int Axis, class T, class C>
KINSYNTH_SUPPORT_INLINE constexpr void translate(Frame<T, C>& f, const T& d) noexcept {
  move_along(f.origin, f.axis[Axis], d);
}

// A frame as 12 values (its axes, then its origin, component by component),
// as Prepared keeps the frame before the first joint, and back; a column
// from 3 values.
template <class T, class C>
KINSYNTH_SUPPORT_INLINE constexpr void store_frame(const Frame<T, C>& f, T* values) noexcept {
  for (int r = 0; r < 3; ++r) {
    for (int a = 0; a < 3; ++a) values[3 * a + r] = f.axis[a][r];
    values[9 + r] = f.origin[r];
  }
}
template <class T>
KINSYNTH_SUPPORT_INLINE Column<T> load_column(const T* values) noexcept {
  return Column<T>::make(values[0], values[1], values[2]);
}
template <class T>
KINSYNTH_SUPPORT_INLINE Frame<T> load_frame(const T* values) noexcept {
  return {{load_column(values), load_column(values + 3), load_column(values + 6)}, load_column(values + 9)};
}

template <class T>
KINSYNTH_SUPPORT_INLINE void store_rotation(const Frame<T>& f, T* rotation) noexcept {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rotation[3 * r + c] = f.axis[c][r];
}

// A column's three values, in any of its representations (prepare() stores
// the axes and origins of the free factors before the first joint, kept as
// Components, which load_column reads back).
template <class T, class C>
KINSYNTH_SUPPORT_INLINE constexpr void store(const C& x, T* out) noexcept {
  for (int r = 0; r < 3; ++r) out[r] = x[r];
}

// The joints' axes and origins in the base frame, as the recurrence passes
// them, for the joint Jacobian: as columns where the cross product is one
// on the lanes, else component by component over the joints (axis[r][j]),
// as store_joint_jacobian's loops read them.
template <class T, int Dof, bool AsColumns = detail::has_lane_cross<Column<T>>>
struct JointAxes {
  Column<T> axis[Dof];
  Column<T> origin[Dof];
};
template <class T, int Dof>
struct JointAxes<T, Dof, false> {
  T axis[3][Dof];
  T origin[3][Dof];
};

// Joint j moves along or about axis Axis of f.
template <int Axis, class T, int Dof, bool AsColumns>
KINSYNTH_SUPPORT_INLINE void record_joint(JointAxes<T, Dof, AsColumns>& joints, int j, const Frame<T>& f) noexcept {
  if constexpr (AsColumns) {
    joints.axis[j] = f.axis[Axis];
    joints.origin[j] = f.origin;
  } else {
    for (int r = 0; r < 3; ++r) {
      joints.axis[r][j] = f.axis[Axis][r];
      joints.origin[r][j] = f.origin[r];
    }
  }
}

// The 6 x Dof row-major joint Jacobian of the point `tool` for revolute
// joints: column j is w x (tool - o) over w, for a turn about the axis w
// through o. (A prismatic joint's column is then set by
// set_prismatic_column.) With four lanes, one cross product per joint on
// the vectors; otherwise each row is a loop over the joints, which the
// compiler vectorises (with two lanes and a scalar, 7-10 % faster than a
// cross product per joint). Declared inline: as a template alone GCC kept
// it a call (at -O2 and -O3), which made the PUMA-560's prepared FK + joint
// Jacobian 6-9 % slower; each header calls it from one place.
template <class T, int Dof, bool AsColumns>
KINSYNTH_SUPPORT_INLINE void store_joint_jacobian(const JointAxes<T, Dof, AsColumns>& joints, const Column<T>& tool,
                                                  T* J) noexcept {
  if constexpr (AsColumns) {
    for (int j = 0; j < Dof; ++j) {
      const Column<T>& w = joints.axis[j];
      const Column<T> moved = cross(w, tool - joints.origin[j]);  // FourLanes' own
      for (int r = 0; r < 3; ++r) {
        J[r * Dof + j] = moved[r];
        J[(3 + r) * Dof + j] = w[r];
      }
    }
  } else {
    const auto& w = joints.axis;
    T lever[3][Dof];
    for (int r = 0; r < 3; ++r)
      for (int j = 0; j < Dof; ++j) lever[r][j] = tool[r] - joints.origin[r][j];
    for (int r = 0; r < 3; ++r) {
      const int a = (r + 1) % 3, b = (r + 2) % 3;
      for (int j = 0; j < Dof; ++j) J[r * Dof + j] = w[a][j] * lever[b][j] - w[b][j] * lever[a][j];
    }
    for (int r = 0; r < 3; ++r)
      for (int j = 0; j < Dof; ++j) J[(3 + r) * Dof + j] = w[r][j];
  }
}

// Column j of the joint Jacobian for a prismatic joint along the axis w:
// w over 0.
template <class T, int Dof, bool AsColumns>
KINSYNTH_SUPPORT_INLINE void set_prismatic_column(const JointAxes<T, Dof, AsColumns>& joints, int j, T* J) noexcept {
  for (int r = 0; r < 3; ++r) {
    if constexpr (AsColumns)
      J[r * Dof + j] = joints.axis[j][r];
    else
      J[r * Dof + j] = joints.axis[r][j];
    J[(3 + r) * Dof + j] = T(0);
  }
}

// Column k of a Rows x Columns row-major identification Jacobian (Rows 3:
// position; 6: position, then orientation) for an elementary motion: a
// turn about the unit axis w through o moves the tool point by
// w × (tool - o) and turns the frame by w; a translation along w moves it
// by w.
template <int Rows, int Columns, class T>
KINSYNTH_SUPPORT_INLINE void store_rotation_column(T* J, int k, const Column<T>& w, const Column<T>& o,
                                                   const Column<T>& tool) noexcept {
  static_assert(Rows == 3 || Rows == 6, "position rows, then orientation rows");
  const Column<T> moved = cross(w, tool - o);
  for (int r = 0; r < 3; ++r) J[r * Columns + k] = moved[r];
  if constexpr (Rows == 6)
    for (int r = 0; r < 3; ++r) J[(3 + r) * Columns + k] = w[r];
}
template <int Rows, int Columns, class T>
KINSYNTH_SUPPORT_INLINE void store_translation_column(T* J, int k, const Column<T>& w) noexcept {
  static_assert(Rows == 3 || Rows == 6, "position rows, then orientation rows");
  for (int r = 0; r < 3; ++r) J[r * Columns + k] = w[r];
  if constexpr (Rows == 6)
    for (int r = 0; r < 3; ++r) J[(3 + r) * Columns + k] = T(0);
}

}  // namespace kinsynth::support
