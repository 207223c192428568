#include "activedoor/obstacle_detection/register.h"

#include "activedoor/obstacle_detection/obstacle_detection.h"

namespace activedoor::obstacle_detection {

void RegisterComponents(runtime::ComponentRegistry& registry) {
  registry.Add(runtime::MakeComponentType<ObstacleDetection>(
      "perception.obstacle_detection",
      "the ultrasonic array's echo distances as obstacle_set spheres in the car frame at the "
      "measured door angle, sized by the sensor's cone"));
}

}  // namespace activedoor::obstacle_detection
