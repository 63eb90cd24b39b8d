// Field evaluation must not touch the heap (no heap allocation inside an evaluation).
// Truth source: a counting replacement of the global operator new (this test is its own executable,
// so the replacement affects nothing else).
#include <vector>

#include <gtest/gtest.h>

#include "fieldmodels/field_model.hpp"
#include "fieldmodels/model_catalog.hpp"

#include "allocation_counter.hpp"

namespace magsim {
namespace {

TEST(FieldAllocation, SingleAndBatchEvaluationDoNotAllocate) {
  GeomagneticField field(LoadModel("IGRF14"), FieldKind::kReference);
  field.SetDecimalYear(2025.0);
  std::vector<Eigen::Vector3d> points, fields(1000);
  for (int i = 0; i < 1000; ++i) points.emplace_back(6.9e6 * std::cos(0.01 * i), 1e5 * i, 6.9e6 * std::sin(0.01 * i));
  const long before = testing::Allocations();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : points) sum += field.FieldEcef(p);
  field.FieldEcefBatch(points, fields);
  field.SetDecimalYear(2025.0);  // same year: no re-interpolation, no allocation
  EXPECT_EQ(testing::Allocations() - before, 0);
  EXPECT_TRUE(sum.allFinite());
}

}  // namespace
}  // namespace magsim
