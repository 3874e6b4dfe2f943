#include "symbolic/elementary_matrix.hpp"

namespace kinsynth::symbolic {

GiNaC::matrix translation_matrix(Axis axis, const GiNaC::ex& distance) {
  GiNaC::matrix m = GiNaC::ex_to<GiNaC::matrix>(GiNaC::unit_matrix(4));
  m(static_cast<unsigned>(axis), 3) = distance;
  return m;
}

GiNaC::matrix rotation_matrix(Axis axis, const GiNaC::ex& cosine, const GiNaC::ex& sine) {
  GiNaC::matrix m = GiNaC::ex_to<GiNaC::matrix>(GiNaC::unit_matrix(4));
  // The two axes after `axis` in cyclic order x -> y -> z -> x span the
  // plane of the rotation, which keeps the right-hand sense for all three.
  const unsigned a = static_cast<unsigned>(axis);
  const unsigned u = (a + 1) % 3;
  const unsigned v = (a + 2) % 3;
  m(u, u) = cosine;
  m(u, v) = -sine;
  m(v, u) = sine;
  m(v, v) = cosine;
  return m;
}

}  // namespace kinsynth::symbolic
