// Trials summed up per controller and the choice of the best net: never one
// that fell, the farthest mean distance, and a table that names it.
#include "lib/control/selection.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace {

control::TrialResult trial(const std::string& name, int net, double distance, bool fell) {
  control::TrialResult r;
  r.controller = name;
  r.spec.kind = net < 0 ? control::ControllerKind::Teacher : control::ControllerKind::Net;
  r.spec.net = net;
  r.summary.distance = distance;
  r.summary.fell = fell;
  r.reference_distance = 2.0;
  return r;
}

TEST(Selection, TheFarthestNetWithoutAFallIsChosen) {
  const std::vector<control::TrialResult> results = {
      trial("a.net", 0, 2.0, false), trial("b.net", 1, 3.5, true),  trial("c.net", 2, 1.7, false),
      trial("a.net", 0, 2.2, false), trial("b.net", 1, 3.6, false), trial("c.net", 2, 2.7, false),
  };
  const auto stats = control::summarise(results);
  ASSERT_EQ(stats.size(), 3u);
  EXPECT_EQ(stats[0].controller, "a.net");
  EXPECT_EQ(stats[0].trials, 2);
  EXPECT_DOUBLE_EQ(stats[0].mean_distance(), 2.1);
  EXPECT_EQ(stats[1].falls, 1);
  EXPECT_EQ(stats[2].walks, 1);  // 1.7 m is under 90% of the 2 m reference
  EXPECT_EQ(control::select_best(stats), 2) << "b walks farthest but fell once";
  EXPECT_EQ(control::selection_tsv(stats),
            "controller\ttrials\tfalls\twalks\tmean_distance_m\tmin_distance_m\tmax_distance_m\tselected\n"
            "a.net\t2\t0\t2\t2.1000\t2.0000\t2.2000\t0\n"
            "b.net\t2\t1\t1\t3.5500\t3.5000\t3.6000\t0\n"
            "c.net\t2\t0\t1\t2.2000\t1.7000\t2.7000\t1\n");
}

TEST(Selection, NoneWhenEveryNetFellAndNeverTheTeacher) {
  const auto stats =
      control::summarise({trial("ellipse", -1, 9.0, false), trial("a.net", 0, 2.0, true), trial("b.net", 1, 3.0, true)});
  EXPECT_EQ(control::select_best(stats), -1);
  EXPECT_EQ(control::selection_tsv(stats).find("\t1\n"), std::string::npos);
}

TEST(Selection, ByWalksTheMostWalkingTrialsThenFewestFallsThenDistance) {
  using control::SelectBy;
  // a: 1 walk; b: 2 walks, 1 fall; c: 2 walks, no fall, shorter; d: 2 walks, no fall, farther.
  const auto stats = control::summarise({
      trial("ellipse", -1, 9.0, false), trial("a.net", 0, 2.0, false), trial("a.net", 0, 1.0, false),
      trial("a.net", 0, 1.0, false),    trial("b.net", 1, 2.0, false), trial("b.net", 1, 2.0, false),
      trial("b.net", 1, 0.5, true),     trial("c.net", 2, 2.0, false), trial("c.net", 2, 2.0, false),
      trial("c.net", 2, 1.0, false),    trial("d.net", 3, 2.5, false), trial("d.net", 3, 2.5, false),
      trial("d.net", 3, 1.0, false),
  });
  EXPECT_EQ(control::select_best(stats, SelectBy::Walks), 4);  // d.net
  EXPECT_EQ(control::select_best(stats, SelectBy::Distance), 4);
  const auto three = control::summarise({trial("b.net", 1, 2.0, false), trial("b.net", 1, 2.0, false),
                                         trial("b.net", 1, 0.5, true), trial("c.net", 2, 2.0, false),
                                         trial("c.net", 2, 2.0, false), trial("c.net", 2, 1.0, false)});
  EXPECT_EQ(control::select_best(three, SelectBy::Walks), 1) << "same walks, c fell less";
  // Every net fell somewhere: distance selects none, walks still one.
  const auto fallen = control::summarise({trial("a.net", 0, 2.0, true), trial("a.net", 0, 2.0, false),
                                          trial("b.net", 1, 1.0, true), trial("b.net", 1, 3.0, true)});
  EXPECT_EQ(control::select_best(fallen, SelectBy::Distance), -1);
  EXPECT_EQ(control::select_best(fallen, SelectBy::Walks), 0);
  EXPECT_NE(control::selection_tsv(fallen, SelectBy::Walks).find("a.net\t2\t1\t1\t2.0000\t2.0000\t2.0000\t1\n"),
            std::string::npos);
  const auto none = control::summarise({trial("a.net", 0, 0.5, true), trial("ellipse", -1, 9.0, false)});
  EXPECT_EQ(control::select_best(none, SelectBy::Walks), -1) << "no net walked; the teacher is never chosen";
  EXPECT_EQ(control::select_by_name("walks"), SelectBy::Walks);
  EXPECT_THROW(control::select_by_name("fastest"), std::invalid_argument);
}

// The walks verdict needs its reference: a result without one (a caller that
// did not get it from run_trials) is an error, never "walks".
TEST(Selection, NoWalksVerdictWithoutTheReference) {
  control::TrialResult r = trial("a.net", 0, 2.0, false);
  EXPECT_TRUE(r.walks());
  r.reference_distance.reset();
  EXPECT_THROW(r.walks(), std::logic_error);
  EXPECT_THROW(control::summarise({r}), std::logic_error);
}

}  // namespace
