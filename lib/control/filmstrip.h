#pragma once
// A side-view filmstrip of a walk (the paper's Figures 7 and 8): at regular
// gait times the 13 links drawn as their boxes' outlines, each frame shifted
// right and centred on the body. Data for gnuplot "with lines lc variable":
// x, y (m), colour (1 left legs and body, 2 right legs), one polygon of five
// points per link and a blank line after it; the right legs first, so that
// the left side is drawn on top. The boxes are the robot model's.
#include <string>

#include "lib/robot/robot_model.h"
#include "lib/robot/run_walk.h"

namespace control {

struct FilmstripOptions {
  double from = 0;     // gait time of the first frame, s
  double every = 0.5;  // s between frames
  int frames = 9;
  double gap = 0.75;   // m between frames on the page
};

class FilmstripRecorder : public robot::WalkObserver {
 public:
  FilmstripRecorder(const robot::RobotModel& model, const FilmstripOptions& options);
  void control_step(const robot::Observation& observation, const robot::Angles& targets,
                    const robot::Simulation& sim) override;
  const std::string& text() const { return text_; }

 private:
  robot::RobotModel model_;
  FilmstripOptions options_;
  std::string text_;
};

}  // namespace control
