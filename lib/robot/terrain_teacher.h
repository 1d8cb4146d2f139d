#pragma once
// A blind teacher for uneven ground (issue 23): the reflex teacher's rules
// (reflex_teacher.h: posture offsets from the IMU, touchdown on contact) on a
// crouched gait, and a heading reflex, using only what the robot senses (no
// terrain map):
//
//  - A crouched ellipse of its own (y0, height, in place of the gait's): the
//    body 3 cm lower leaves the legs room to extend onto lower ground and
//    lowers the centre of mass; the knees' limits then cap the swing height
//    at 5.5 cm (y0 + height >= -21.5 cm).
//  - Heading: a paw's stride (its x about the ellipse centre x0) is scaled by
//    1 + side · clamp(heading_gain · yaw, ±max_heading_scale), side = +1 for
//    the left legs and -1 for the right, so that a body turned left takes
//    longer strides on the left and turns back. A trot's first paw on a ramp
//    or a step yaws the body, which then walks along the flight, not over it.
// Which rules help and which do not is measured in docs/terrain.md.
#include <array>

#include "lib/robot/reflex_teacher.h"

namespace robot {

struct TerrainReflexOptions {
  double y0 = -0.27;     // m, the ellipse centre below the hip (the paper's -0.30)
  double height = 0.055; // m, the swing height (the paper's 0.085)
  ReflexOptions posture{0.12, 0.05, 0.1, 0.03, true};  // roll gain 0.12 m/rad, largest offset 3 cm (docs/terrain.md)
  double heading_gain = 0;         // stride share per rad of yaw (off: docs/terrain.md)
  double max_heading_scale = 0.5;  // largest share
};

class TerrainTeacher : public GaitController {
 public:
  // `teacher` with the options' y0 and height. Throws std::invalid_argument
  // for negative options, a heading scale of 1 or more, or offsets and
  // strides the legs cannot follow.
  TerrainTeacher(const RobotModel& model, const TeacherOptions& teacher, const TerrainReflexOptions& options);
  Angles targets(const Observation& observation) override;
  const Angles& start_pose() const { return start_pose_; }  // of the crouched ellipse
  const IkStatistics& statistics() const { return statistics_; }

 private:
  TeacherOptions teacher_;
  TerrainReflexOptions options_;
  Gait gait_;
  Ik ik_;
  Angles start_pose_{};
  IkStatistics statistics_;
  std::array<TouchdownState, kLegs> legs_{};
};

}  // namespace robot
