#pragma once
// A blind teacher for uneven ground (issue 23): the reflex teacher's posture
// reflex (reflex_teacher.h) with the reflexes stairs, ramps and rough floors
// call for, using only what the robot senses (bumpers, IMU), no terrain map:
//
//  - Stance height from touchdown: a paw whose bumper closes in the
//    descending half of its swing stops there, and its stance starts at that
//    height; the held offset then relaxes to the nominal stance height over
//    `relax` of the stance, so that the body rises onto a step (or sinks off
//    one) gradually instead of in one control step.
//  - Stepping down: a paw that ends its swing without contact goes on down at
//    step_down_speed until its bumper closes (at most max_step_down), and
//    relaxes from there.
//  - Swing height: `swing_extra` higher than the ellipse's at the top of the
//    swing, so that a paw clears a riser it does not know about.
//  - Pitch levelled by the hind legs: besides the posture reflex, the rear
//    stance paws move down (the legs extend) by rear_pitch_gain per radian of
//    nose-up pitch, up to rear_max_offset.
// Every choice was measured on tuning seeds (docs/terrain.md).
#include <array>

#include "lib/robot/reflex_teacher.h"

namespace robot {

struct TerrainReflexOptions {
  ReflexOptions posture;          // roll/pitch reflex (the reflex teacher's defaults); its touchdown unused
  double relax = 1.0;             // share of the stance over which a held offset returns to 0
  double step_down_speed = 0.05;  // m/s
  double max_step_down = 0.06;    // m below the nominal stance height
  double swing_extra = 0.02;      // m, added to the swing height h at the top
  double rear_pitch_gain = 0.1;   // m per rad of pitch, hind legs only
  double rear_max_offset = 0.04;  // m
};

class TerrainTeacher : public GaitController {
 public:
  // Throws std::invalid_argument for negative options or posture offsets
  // the legs cannot follow (as ReflexTeacher). The other offsets are cut to
  // the legs' reach step by step.
  TerrainTeacher(const RobotModel& model, const TeacherOptions& teacher, const TerrainReflexOptions& options);
  Angles targets(const Observation& observation) override;
  const Angles& start_pose() const { return start_pose_; }
  const IkStatistics& statistics() const { return statistics_; }

 private:
  // The paw's height offset (m) from the touchdown and step-down rules at
  // `phase`, updating the leg's state.
  double contact_offset(int leg, double phase, bool bumper, double swing_y, double dt);

  RobotModel model_;
  TeacherOptions teacher_;
  TerrainReflexOptions options_;
  Gait gait_;
  Ik ik_;
  Angles start_pose_{};
  IkStatistics statistics_;
  struct LegState {
    bool touched = true;   // contact came in this swing or stance
    double held = 0;       // m, offset at contact (relative to the nominal stance height)
    double last_y = 0;     // m, last target height
    double last_phase = 0;
    double last_time = 0;
  };
  std::array<LegState, kLegs> legs_{};
};

}  // namespace robot
