// Measurement names read back to the same kind; unknown names are refused.
#include <doctest/doctest.h>

#include "analysis/measurement.hpp"

using namespace kinsynth;

TEST_CASE("measurement names round-trip and unknown names are refused") {
  for (MeasurementKind k : {MeasurementKind::Pose, MeasurementKind::Position, MeasurementKind::RelativePose,
                            MeasurementKind::RelativePosition})
    CHECK(parse_measurement_name(measurement_name(k)) == k);
  CHECK(parse_measurement_name("relative-position") == MeasurementKind::RelativePosition);
  CHECK_FALSE(parse_measurement_name("orientation").has_value());
  CHECK_FALSE(parse_measurement_name("Pose").has_value());
  CHECK(is_relative(MeasurementKind::RelativePose));
  CHECK_FALSE(is_relative(MeasurementKind::Position));
  CHECK(observed_quantity(MeasurementKind::RelativePosition) == Measurement::Position);
  CHECK(observed_quantity(MeasurementKind::RelativePose) == Measurement::Pose);
}
