#include "lib/control/trajectory.h"

#include <Eigen/Geometry>
#include <cstdio>

namespace control {
namespace {

std::string column_name(const std::string& link) {
  std::string name = link;
  for (char& c : name)
    if (c == ' ') c = '_';
  return name;
}

}  // namespace

std::string TrajectoryRecorder::kick_columns() const {
  char buf[96];
  std::snprintf(buf, sizeof buf, "\t%d\t%.5f\t%.5f\n", kicks_, kick_dv_[0], kick_dv_[1]);
  return buf;
}

void TrajectoryRecorder::physics_step(const robot::Simulation& sim, const robot::Angles&) {
  if (!keep_text_) return;
  for (; kicks_seen_ < sim.kicks().size(); ++kicks_seen_) {
    ++kicks_;
    for (int axis = 0; axis < 2; ++axis) kick_dv_[axis] += sim.kicks()[kicks_seen_].delta_v[axis];
  }
}

void TrajectoryRecorder::control_step(const robot::Observation& obs, const robot::Angles& targets,
                                      const robot::Simulation& sim) {
  targets_.push_back(targets);
  if (!keep_text_) return;
  const std::vector<robot::LinkPose> links = sim.link_poses();
  if (header_.empty()) {
    header_ = "t_s\tx_m\ty_m\tz_m\troll_deg\tpitch_deg\tyaw_deg";
    for (const robot::LinkPose& link : links)
      for (const char* c : {"x", "y", "z", "qw", "qx", "qy", "qz"}) header_ += "\t" + column_name(link.name) + "_" + c;
    for (const char* kind : {"measured", "target"})
      for (int leg = 0; leg < robot::kLegs; ++leg)
        for (int j = 0; j < robot::kJointsPerLeg; ++j)
          header_ += std::string("\t") + kind + "_" + robot::leg_name(leg) + "_" + robot::joint_name(j) + "_deg";
    for (int leg = 0; leg < robot::kLegs; ++leg) header_ += std::string("\tbumper_") + robot::leg_name(leg);
    header_ += "\tkick\tkick_dv_x_mps\tkick_dv_z_mps\n";
  }
  if (!pending_.empty()) rows_ << pending_ << kick_columns();
  pending_.clear();
  kicks_ = 0;
  kick_dv_[0] = kick_dv_[1] = 0;
  char buf[64];
  auto put = [&](const char* format, double v) {
    std::snprintf(buf, sizeof buf, format, v);
    pending_ += buf;
  };
  const robot::Pose body = sim.body_pose();
  const robot::Attitude a = robot::attitude(body);
  put("%.3f", obs.time);
  for (double v : body.position) put("\t%.5f", v);
  for (double v : {a.roll, a.pitch, a.yaw}) put("\t%.4f", robot::deg(v));
  for (const robot::LinkPose& link : links) {
    for (double v : link.pose.position) put("\t%.5f", v);
    const Eigen::Matrix3d r = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(link.pose.rotation.data());
    Eigen::Quaterniond q(r);
    q.normalize();
    for (double v : {q.w(), q.x(), q.y(), q.z()}) put("\t%.6f", v);
  }
  for (double v : obs.angles) put("\t%.4f", robot::deg(v));
  for (double v : targets) put("\t%.4f", robot::deg(v));
  for (bool b : obs.bumpers) pending_ += b ? "\t1" : "\t0";
}

std::string TrajectoryRecorder::text() const {
  return header_ + rows_.str() + (pending_.empty() ? "" : pending_ + kick_columns());
}

}  // namespace control
