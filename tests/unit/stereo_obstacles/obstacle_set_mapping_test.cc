// Stereo primitives map onto obstacle_set field by field.
#include "activedoor/stereo_obstacles/obstacle_set_mapping.h"

#include <gtest/gtest.h>

namespace activedoor::stereo_obstacles {
namespace {

TEST(ObstacleSetMapping, EveryPrimitiveBecomesAStereoBoxWithTheImageTime) {
  StereoObstacleSet set;
  set.stamp_ns = 1'234'000'000;
  StereoObstacle a;
  a.id = 0;
  a.center = Eigen::Vector3d(1.5, -1.4, 0.3);
  a.size = Eigen::Vector3d(0.2, 0.1, 0.4);
  a.confidence = 0.75F;
  StereoObstacle b = a;
  b.id = 1;
  b.center.x() = 2.0;
  set.obstacles = {a, b};
  const msg::ObstacleSet out = ToObstacleSet(set, "front_left");
  EXPECT_EQ(out.header().door(), "front_left");
  EXPECT_EQ(out.header().stamp_ns(), 1'234'000'000ULL);
  ASSERT_EQ(out.obstacles().size(), 2U);
  const msg::Obstacle& o = out.obstacles()[0];
  EXPECT_EQ(o.shape(), msg::SHAPE_BOX);
  EXPECT_EQ(o.source(), msg::SOURCE_STEREO_CAMERA);
  EXPECT_DOUBLE_EQ(o.pose().position().y(), -1.4);
  EXPECT_DOUBLE_EQ(o.pose().orientation().w(), 1.0);
  EXPECT_DOUBLE_EQ(o.size().z(), 0.4);  // full edge lengths, as SHAPE_BOX says
  EXPECT_FLOAT_EQ(o.confidence(), 0.75F);
  EXPECT_EQ(out.obstacles()[1].id(), 1U);
  EXPECT_DOUBLE_EQ(out.obstacles()[1].pose().position().x(), 2.0);
}

}  // namespace
}  // namespace activedoor::stereo_obstacles
