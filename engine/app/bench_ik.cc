#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>
#include <map>
#include <ostream>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "app/bench_timing.h"
#include "core/error.h"
#include "core/statistics.h"
#include "ik/solver.h"
#include "ik/standard_problems.h"
#include "skeleton/humanoid.h"

namespace shaker::app {

namespace {

constexpr int kRepeats = 3;
// Solves per timed trial: the thread CPU clock is a system call here (about a microsecond on
// this machine class's VMs), so a trial times a few identical solves and takes their mean.
constexpr int kBatch = 4;

struct KindStats {
  int problems = 0, solved = 0;
  long iterations = 0, solves = 0;
  std::vector<double> us;
  double max_mm = 0.0, max_deg = 0.0;
};

}  // namespace

// `shaker bench ik FILE`: every standard problem solved from the rest pose (feet held, palm and
// gaze goals), each timed as the best of kRepeats trials of kBatch identical solves, one line per
// kind, the unsolved ones with the limits that bind, then the summary line of the issue.
int bench_ik(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  if (args.size() != 1)
    throw Error("usage: shaker bench ik FILE (e.g. ../shared/bench/ik_problems.tsv)");
  std::ifstream in(args[0], std::ios::binary);
  if (!in) throw Error("cannot open '" + args[0] + "'");
  std::stringstream text;
  text << in.rdbuf();
  const CharacterModel& h = humanoid();
  const auto problems = ik::parse_standard_problems(text.str(), args[0], h);
  if (problems.empty()) throw Error(args[0] + ": no problems");

  const Pose rest = h.rest_pose();
  ik::Solver solver;
  std::vector<ik::IkActor> actors(1);
  std::map<std::string, KindStats> kinds;
  std::vector<std::string> kind_order;
  KindStats all;
  std::vector<std::string> unsolved;
  for (const ik::StandardProblem& p : problems) {
    // The best of kRepeats trials of identical (deterministic) solves: the solve's own cost, with
    // less of what other processes on a shared machine add to it. The constraints are built
    // once, outside the timing.
    const auto constraints = ik::standard_constraints(h, p);
    double us = HUGE_VAL;
    ik::IkResult r;
    for (int repeat = 0; repeat < kRepeats; ++repeat) {
      const double t0 = thread_cpu_seconds();
      for (int b = 0; b < kBatch; ++b) {
        actors[0].model = &h;
        actors[0].pose = rest;
        actors[0].reference = nullptr;
        r = solver.solve(actors, constraints);
      }
      us = std::min(us, 1e6 * (thread_cpu_seconds() - t0) / kBatch);
    }
    const ik::StandardErrors e = ik::standard_errors(h, p, actors[0].pose);
    if (!kinds.count(p.kind)) kind_order.push_back(p.kind);
    KindStats& k = kinds[p.kind];
    for (KindStats* s : {&k, &all}) {
      ++s->problems;
      s->iterations += r.iterations;
      s->solves += r.solves;
      s->us.push_back(us);
      if (e.solved()) {
        ++s->solved;
        s->max_mm = std::max(s->max_mm, e.handle_mm);
        s->max_deg = std::max(s->max_deg, e.gaze_deg);
      }
    }
    if (!e.solved()) {
      std::string binds;
      for (const ik::ActiveLimit& l : r.active_limits) {
        binds += (binds.empty() ? "" : ", ") + ik::describe(h, l);
      }
      unsolved.push_back("  unsolved " + std::to_string(p.id) + " " + p.kind + ": palm_mm=" +
                         fixed(e.handle_mm, 1) + " gaze_deg=" + fixed(e.gaze_deg, 3) +
                         " foot_mm=" + fixed(e.foot_mm, 3) + " foot_deg=" + fixed(e.foot_deg, 3) +
                         (e.within_limits ? "" : " LIMIT VIOLATED") +
                         " iterations=" + std::to_string(r.iterations) +
                         " binding: " + (binds.empty() ? "none" : binds));
    }
  }
  for (const std::string& name : kind_order) {
    const KindStats& k = kinds[name];
    out << name << ": problems=" << k.problems << " solved=" << k.solved
        << " median_us=" << fixed(percentile(k.us, 0.5), 1)
        << " p99_us=" << fixed(percentile(k.us, 0.99), 1)
        << " max_residual_mm=" << fixed(k.max_mm, 3) << " max_gaze_deg=" << fixed(k.max_deg, 4)
        << " iterations=" << fixed(double(k.iterations) / k.problems, 1)
        << " solves=" << fixed(double(k.solves) / k.problems, 1) << "\n";
  }
  for (const std::string& u : unsolved) out << u << "\n";
  out << "ik: problems=" << all.problems << " solved=" << all.solved
      << " median_us=" << fixed(percentile(all.us, 0.5), 1)
      << " p99_us=" << fixed(percentile(all.us, 0.99), 1)
      << " max_residual_mm=" << fixed(all.max_mm, 3) << " max_gaze_deg=" << fixed(all.max_deg, 4)
      << "\n";
  return 0;
}

}  // namespace shaker::app
