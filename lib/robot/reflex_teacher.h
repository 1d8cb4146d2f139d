#pragma once
// A closed-loop teacher: the paper's ellipse (Teacher) with two reflexes an
// animal or a legged robot uses, so that its targets depend on the state the
// robot is in, not only on the gait clock (issue 13: an open-loop teacher's
// label is the same in a disturbed state as in the nominal one).
//
//  - Posture: every stance paw target moves up (the leg shortens) on the
//    side and at the end of the body that is high, and down where it is low:
//      dy = clamp(roll_gain · r · side + pitch_gain · p · end, ±max_offset),
//    r = roll + rate_time · roll rate, p = pitch + rate_time · pitch rate,
//    side = +1 for the left legs, -1 for the right; end = +1 front, -1 rear.
//    A swing paw's offset fades out to the top of its swing and back in to
//    its touchdown, so that no target jumps.
//    The legs' IK is the closed form (IkMethod::Analytic).
//  - Touchdown: a paw whose bumper closes in the descending half of its swing
//    stops descending: its target keeps the height it had when contact came
//    until its stance begins.
#include <array>
#include <optional>

#include "lib/robot/teacher.h"

namespace robot {

// Defaults measured on 16 walks of 60 s per setting (notes of issue 13): roll
// 0.1 with rates 0.1 s took the teacher from about half to 13 of 16 walks
// surviving 7 N·s pushes and to 16 of 16 on the 5 mm floor; a pitch gain of
// 0.2 with the rates made the undisturbed walk fall, 0.05 keeps it.
struct ReflexOptions {
  double roll_gain = 0.1;    // m per rad: about levels the body across the 0.2 m hip track
  double pitch_gain = 0.05;  // m per rad (a quarter of levelling over the 0.4 m hip base)
  double rate_time = 0.1;    // s, weight of the rates (damping)
  double max_offset = 0.02;  // m, within the legs' reach on the whole cycle
  bool touchdown = true;
};

// The posture reflex's paw height offset of `leg` (m, + = paw higher, the leg
// shorter), before the swing's fading (reflex_weight) and without touchdown.
double posture_offset(const ReflexOptions& reflex, const Imu& imu, int leg);
// The share of the posture offset a leg at `phase` gets: whole in stance,
// fading out to the top of the swing and back in for the touchdown, so that
// the targets have no jump.
double reflex_weight(double phase);

// A leg's memory between control steps for the touchdown rule.
struct TouchdownState {
  std::optional<double> touchdown_y;  // m, held until stance
  double last_y = 0;                  // m, last target height
};
// The reflex paw target of `leg` at `phase` from its `nominal` (the gait's):
// the posture offset, then, in the descending swing, the height where the
// bumper closed held (ReflexOptions::touchdown). Updates `state`.
PawPoint reflex_paw(const ReflexOptions& reflex, const Observation& observation, int leg, double phase,
                    PawPoint nominal, TouchdownState& state);
// The angles for the reflex paws, or, where a touchdown height held while
// the paw moves on has left the legs' reach, for the gait's own targets.
Angles solve_reflex_paws(Ik& ik, const Gait& gait, const std::array<PawPoint, kLegs>& paws, double t,
                         double max_sole_error, IkStatistics& statistics);

class ReflexTeacher : public GaitController {
 public:
  // Throws std::invalid_argument when the gait, or the gait with the paws
  // max_offset higher or lower, cannot be followed, or for negative options.
  ReflexTeacher(const RobotModel& model, const TeacherOptions& teacher, const ReflexOptions& reflex);
  // Uses the observation's IMU and bumpers; remembers touchdowns between calls.
  Angles targets(const Observation& observation) override;
  const Angles& start_pose() const { return start_pose_; }
  const IkStatistics& statistics() const { return statistics_; }

 private:
  TeacherOptions teacher_;
  ReflexOptions reflex_;
  Gait gait_;
  Ik ik_;
  Angles start_pose_{};
  IkStatistics statistics_;
  std::array<TouchdownState, kLegs> legs_{};
};

}  // namespace robot
