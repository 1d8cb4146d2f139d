// A sweep's text form: read back as written, every refusal one line at the
// row it is about, and each part the request ode-runner --condition makes.
#include "lib/control/sweep.h"

#include <gtest/gtest.h>

#include <string>

namespace {

using control::Sweep;

const std::string kHeader = "part\tcondition\tcontroller\tnets\ttrials\tseed\tduration\tcontext_init\n";
const std::string kText = kHeader +
                          "0001\tnone\tellipse\t\t20\t1\t120\tfile\n"
                          "0002\tpush 5 N s\tnet\ta.net b.net\t10\t7\t0.5\t0.2\n";

// What read_sweep says about `text` ("" when it reads it).
std::string refusal(const std::string& text) {
  try {
    control::read_sweep(text, "s.tsv");
  } catch (const stats::TableError& e) {
    return e.what();
  }
  return "";
}

TEST(Sweep, ItsTextReadsBackAsWritten) {
  const Sweep sweep = control::read_sweep(kText, "s.tsv");
  ASSERT_EQ(sweep.parts.size(), 2u);
  const control::SweepPart& net = sweep.parts[1];
  EXPECT_EQ(net.name, "0002");
  EXPECT_EQ(net.condition, "push 5 N s");
  EXPECT_EQ(net.controller, "net");
  EXPECT_EQ(net.nets, (std::vector<std::string>{"a.net", "b.net"}));
  EXPECT_EQ(net.trials, 10);
  EXPECT_EQ(net.seed, 7u);
  EXPECT_EQ(net.duration, 0.5);
  EXPECT_EQ(net.context_init, 0.2f);
  EXPECT_EQ(net.line, 3);
  EXPECT_FALSE(sweep.parts[0].context_init);
  EXPECT_TRUE(sweep.parts[0].nets.empty());
  EXPECT_EQ(control::write_sweep(sweep), kText);

  // Columns in any order; a sweep made in code writes what reads back to it.
  const Sweep shuffled = control::read_sweep(
      "seed\tpart\tcondition\tcontroller\tnets\ttrials\tduration\tcontext_init\n3\tx\tmotors 50%\treflex\t\t2\t1e-3\t"
      "file\n",
      "t.tsv");
  EXPECT_EQ(shuffled.parts[0].seed, 3u);
  EXPECT_EQ(shuffled.parts[0].duration, 0.001);
  const Sweep again = control::read_sweep(control::write_sweep(shuffled), "t.tsv");
  EXPECT_EQ(again.parts[0].condition, "motors 50%");
  EXPECT_EQ(control::write_sweep(again),
            kHeader + "x\tmotors 50%\treflex\t\t2\t3\t0.001\tfile\n");
}

TEST(Sweep, EachBadRowIsOneLineAtItsLine) {
  const std::string good = "0001\tnone\tellipse\t\t20\t1\t120\tfile\n";
  EXPECT_EQ(refusal(""), "s.tsv:1: empty file: no header");
  EXPECT_EQ(refusal(kHeader), "s.tsv:1: no parts");
  EXPECT_EQ(refusal("part\tcondition\n"), "s.tsv:1: no column \"controller\" in the header (near \"part\\tcondition\")");
  EXPECT_EQ(refusal("speed\t" + kHeader), "s.tsv:1: unknown column \"speed\" (near \"speed\")");
  EXPECT_EQ(refusal(kHeader + good + "0002\tnone\n"),
            "s.tsv:3: 2 fields where the header has 8 (near \"0002\\tnone\")");
  EXPECT_EQ(refusal(kHeader + "0001\tnone\tellipse\t\tmany\t1\t120\tfile\n"),
            "s.tsv:2: trials is not a whole number (near \"many\")");
  EXPECT_EQ(refusal(kHeader + "0001\tnone\tellipse\t\t1\t-1\t120\tfile\n"),
            "s.tsv:2: seed is not a whole number from 0 to 2^64 - 1 (near \"-1\")");
  EXPECT_EQ(refusal(kHeader + "0001\tnone\tellipse\t\t1\t1\t2 min\tfile\n"),
            "s.tsv:2: duration is not a number (near \"2 min\")");
  EXPECT_EQ(refusal(kHeader + "0001\tnone\tnet\ta.net\t1\t1\t120\tzero\n"),
            "s.tsv:2: context_init is neither \"file\" nor a number (near \"zero\")");
  EXPECT_EQ(refusal(kHeader + good + good), "s.tsv:3: part 0001 twice (near \"0001\")");
  EXPECT_EQ(refusal(kHeader + "\tnone\tellipse\t\t1\t1\t120\tfile\n"), "s.tsv:2: a part without a name");
  EXPECT_EQ(refusal(kHeader + "0001\tnone\trobot\t\t1\t1\t120\tfile\n"),
            "s.tsv:2: no controller \"robot\" (net, ellipse, reflex or terrain) (near \"robot\")");
}

// validate(): the walks as WalkRequest::validate bounds them, named by part.
TEST(Sweep, PartsAreValidatedAsWalkRequests) {
  const auto part = [](const std::string& fields) { return refusal(kHeader + "0001\t" + fields + "\n"); };
  EXPECT_EQ(part("push 9 N s\tellipse\t\t1\t1\t120\tfile"), "s.tsv:2: part 0001: no condition \"push 9 N s\"");
  EXPECT_EQ(part("none\tnet\t\t1\t1\t120\tfile"), "s.tsv:2: part 0001: a net controller needs net files");
  EXPECT_EQ(part("none\tellipse\ta.net\t1\t1\t120\tfile"),
            "s.tsv:2: part 0001: net files walk only as the net controller, not ellipse");
  EXPECT_EQ(part("none\tellipse\t\t0\t1\t120\tfile"), "s.tsv:2: part 0001: the trials must be at least 1, not 0");
  EXPECT_EQ(part("none\tellipse\t\t100000000\t1\t120\tfile"),
            "s.tsv:2: part 0001: 100000000 walks are more than one run takes (100000): split them into several runs");
  EXPECT_EQ(part("none\tellipse\t\t99999999999\t1\t120\tfile"),
            "s.tsv:2: part 0001: 2147483647 walks are more than one run takes (100000): split them into several runs");
  EXPECT_EQ(part("none\tnet\ta.net b.net\t60000\t1\t120\tfile"),
            "s.tsv:2: part 0001: 120000 walks are more than one run takes (100000): split them into several runs");
  EXPECT_EQ(part("none\tellipse\t\t1\t1\t1e308\tfile"),
            "s.tsv:2: part 0001: a walk of 1e+308 s is longer than one run takes (100000 s)");
  EXPECT_EQ(part("none\tellipse\t\t1\t1\t0\tfile"), "s.tsv:2: part 0001: the walk's duration must be positive, not 0 s");

  // A sweep made in code: what its text could not hold.
  Sweep sweep = control::read_sweep(kText, "s.tsv");
  sweep.parts[1].nets = {"my net.net"};
  EXPECT_THROW(sweep.validate(), stats::TableError);
  sweep.parts[1].nets = {"a.net"};
  sweep.parts[1].name = "a\tb";
  try {
    sweep.validate();
    FAIL();
  } catch (const stats::TableError& e) {
    EXPECT_STREQ(e.what(), "s.tsv:3: a tab or line break in a field of part a\tb");
  }
}

// Each part's request is what ode-runner makes of the equivalent options:
// --controller C | NETS, --trials, --seed, --duration, --condition,
// --context-init; the rest is the base's.
TEST(Sweep, APartIsTheRequestOfItsOdeRunnerOptions) {
  const Sweep sweep = control::read_sweep(kText, "s.tsv");
  control::WalkRequest base;
  base.threads = 1;
  base.setup.run.control_step = 0.02;
  std::vector<std::string> read;
  const auto reader = [&read](const std::string& path) {
    read.push_back(path);
    return "text of " + path;
  };
  const auto all = control::part_requests(sweep, base, reader);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(read, (std::vector<std::string>{"a.net", "b.net"}));
  EXPECT_EQ(all[0].controller, "ellipse");
  EXPECT_TRUE(all[0].nets.empty());
  EXPECT_EQ(all[0].trials, 20);
  EXPECT_EQ(all[0].duration, 120);
  EXPECT_EQ(all[0].conditions, (std::vector<std::string>{"none"}));
  EXPECT_FALSE(all[0].context_init);
  const control::WalkRequest& net = all[1];
  EXPECT_EQ(net.controller, "net");
  ASSERT_EQ(net.nets.size(), 2u);
  EXPECT_EQ(net.nets[1].name, "b.net");
  EXPECT_EQ(net.nets[1].text, "text of b.net");
  EXPECT_EQ(net.trials, 10);
  EXPECT_EQ(net.setup.seed, 7u);
  EXPECT_EQ(net.duration, 0.5);
  EXPECT_EQ(net.conditions, (std::vector<std::string>{"push 5 N s"}));
  EXPECT_EQ(net.context_init, 0.2f);
  EXPECT_EQ(net.threads, 1);
  EXPECT_EQ(net.setup.run.control_step, 0.02);
  EXPECT_EQ(net.walks(), 2 * 10);

  read.clear();
  const auto one = control::part_requests(sweep, base, reader, "0001");
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].controller, "ellipse");
  EXPECT_TRUE(read.empty());
  try {
    control::part_requests(sweep, base, reader, "0003");
    FAIL();
  } catch (const control::RequestError& e) {
    EXPECT_STREQ(e.what(), "no part \"0003\" in s.tsv");
  }
  // The base's disturbances and a condition together: refused at the part.
  base.setup.disturbances.payload = 1;
  try {
    control::part_requests(sweep, base, reader, "0002");
    FAIL();
  } catch (const stats::TableError& e) {
    EXPECT_EQ(e.line(), 3);
  }
}

}  // namespace
