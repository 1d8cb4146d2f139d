// Real-time factor of the teacher walk (1 s settle + 300 s gait by default)
// for the default (sole contact, speculative motor rows, 12.5 ms, step
// split, the Powell table), the one before it (4 corners, boxed motor rows,
// 5 ms, Powell every step), each change alone, and other configurations,
// with the gait change (distance against the default) that each costs. Also
// the IK alone. Survival under the robustness table's disturbances is
// bench/physics_agreement.sh's part.
//   teacher_bench [--seconds S] [--repeat R] [--only TEXT] [--robustness-table PAPER_OUT]
// (--only runs the configurations whose name contains TEXT, and the default
// first as the reference; --robustness-table then times the full robustness
// table with the nets of that samples/paper.sh output and this build's
// tools, through bench/robustness_table_time.sh.)
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "lib/robot/run_walk.h"
#include "lib/robot/teacher.h"

namespace {

using namespace robot;

struct Config {
  const char* name;
  PawContact paw;
  int contacts;
  MotorRows motors;
  IkMethod ik;
  double physics_step;
  bool table;
};

// CPU time of this thread: less disturbed than wall time when other jobs
// share the machine.
double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

WalkSummary walk(const Config& c, long steps, double& cpu) {
  RobotModel model;
  model.contact.paw_contact = c.paw;
  model.contact.max_points = c.contacts;
  TeacherOptions t;
  t.ik.method = c.ik;
  t.tabulate = c.table;
  Teacher teacher(model, t);
  RunOptions o;
  o.control_steps = steps;
  o.start_pose = teacher.start_pose();
  o.simulation.physics_step = c.physics_step;
  o.simulation.motor_rows = c.motors;
  const double start = cpu_now();
  WalkSummary s = run_walk(model, o, teacher);
  cpu = cpu_now() - start;
  return s;
}

double ik_seconds(IkMethod method, long steps) {
  RobotModel model;
  TeacherOptions t;
  t.ik.method = method;
  t.tabulate = false;  // the solver's own cost
  Teacher teacher(model, t);
  const double start = cpu_now();
  double sink = 0;
  for (long c = 0; c < steps; ++c) sink += teacher.targets_at(0.05 * c)[0];
  const double s = cpu_now() - start;
  return sink == 12345.0 ? 0 : s;  // keeps the loop from being optimised away
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 300;
  int repeat = 1;
  std::string only, paper_out;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--seconds")) seconds = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--repeat")) repeat = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--only")) only = argv[i + 1];
    else if (!std::strcmp(argv[i], "--robustness-table")) paper_out = argv[i + 1];
  }
  const long steps = static_cast<long>(seconds / 0.05 + 0.5);
  constexpr PawContact S = PawContact::Sole, C = PawContact::Corners;
  constexpr MotorRows Spec = MotorRows::Speculative, Box = MotorRows::Boxed;
  constexpr IkMethod P = IkMethod::Powell, A = IkMethod::Analytic;
  const std::vector<Config> configs = {
      {"default (sole, speculative motors, 12.5 ms, Powell table)", S, 4, Spec, P, 0.0125, true},
      {"before (4 corners, boxed motors, 5 ms, Powell every step)", C, 4, Box, P, 0.005, false},
      {"sole alone (boxed motors, 5 ms)", S, 4, Box, P, 0.005, false},
      {"speculative motors alone (4 corners, 5 ms)", C, 4, Spec, P, 0.005, false},
      {"10 ms alone (4 corners, boxed motors)", C, 4, Box, P, 0.010, false},
      {"Powell table alone (4 corners, boxed motors, 5 ms)", C, 4, Box, P, 0.005, true},
      {"default at 10 ms", S, 4, Spec, P, 0.010, true},
      {"default, Powell every step (--no-ik-table)", S, 4, Spec, P, 0.0125, false},
      {"default, analytic IK", S, 4, Spec, A, 0.0125, false},
      {"default at 5 ms", S, 4, Spec, P, 0.005, true},
      {"4 corners, analytic IK, 5 ms", C, 4, Box, A, 0.005, false},
      {"2 corners, 5 ms", C, 2, Box, P, 0.005, false},
      {"1 corner, 5 ms", C, 1, Box, P, 0.005, false},
      {"2 corners, 10 ms", C, 2, Box, P, 0.010, true},
      {"1 corner, 10 ms", C, 1, Box, P, 0.010, true},
  };

  std::printf("config\tdistance_m\tdistance_vs_default_pct\tlateral_drift_m\tmax_roll_deg\tfell\twall_s\trtf_wall\tcpu_s\trtf_cpu\n");
  double reference = 0;
  for (const Config& c : configs)
    for (int r = 0; r < repeat; ++r) {
      if (&c != &configs[0] && std::string(c.name).find(only) == std::string::npos) continue;
      double cpu = 0;
      const WalkSummary s = walk(c, steps, cpu);
      if (&c == &configs[0] && r == 0) reference = s.distance;
      std::printf("%s\t%.3f\t%+.2f\t%.4f\t%.2f\t%d\t%.2f\t%.1f\t%.2f\t%.1f\n", c.name, s.distance,
                  100 * (s.distance - reference) / reference, s.lateral_drift, s.max_roll, s.fell ? 1 : 0,
                  s.wall_seconds, s.sim_seconds / s.wall_seconds, cpu, s.sim_seconds / cpu);
      std::fflush(stdout);
    }
  std::printf("IK alone for %ld control steps (4 legs each), CPU: Powell %.3f s, analytic %.4f s\n", steps,
              ik_seconds(IkMethod::Powell, steps), ik_seconds(IkMethod::Analytic, steps));
  if (paper_out.empty()) return 0;
  std::fflush(stdout);
  const std::string command = std::string("'") + BENCH_DIR + "/robustness_table_time.sh' '" + TOOLS_DIR + "' '" +
                              paper_out + "'";
  return std::system(command.c_str()) == 0 ? 0 : 1;
}
