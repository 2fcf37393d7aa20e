// Solver behaviour on small cases: still states stay still, failures are clear errors,
// and the result does not depend on the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "breakwave/bake/scene.hpp"

using namespace breakwave::bake;
using mps::ParticleType;

namespace {

std::string box_scene(const std::string& extra,
                      const char* fluid = "x = [0.0, 0.1]\ny = [0.0, 0.08]") {
  return "[physics]\nl0 = 0.01\n" + extra +
         "\n[time]\nend = 1.0\n[tank]\nwidth = 0.1\nheight = 0.12\n[[fluid]]\n" + fluid + "\n";
}

std::unique_ptr<mps::Solver> solver_for(const std::string& text,
                                        std::vector<std::string> overrides = {}) {
  auto s = parse_scene(text, "test.toml", overrides);
  EXPECT_TRUE(s.ok()) << s.status().message();
  if (!s.ok()) return nullptr;
  auto solver = make_solver(s.value());
  EXPECT_TRUE(solver.ok()) << solver.status().message();
  return solver.ok() ? std::move(solver.value()) : nullptr;
}

double max_fluid_speed(const mps::Solver& s) {
  double v = 0.0;
  const auto& p = s.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == ParticleType::fluid) v = std::max(v, std::hypot(p.vx[i], p.vy[i]));
  return v;
}

}  // namespace

TEST(MpsSolver, EmptyFluidIsClearError) {
  mps::Particles p;
  p.push(ParticleType::wall, 0.0, 0.0);
  auto s = mps::Solver::create(mps::SolverSettings{}, p);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("no fluid"), std::string::npos) << s.status().message();
}

TEST(MpsSolver, BadSettingsAreErrors) {
  mps::Particles p;
  p.push(ParticleType::fluid, 0.0, 0.0);
  mps::SolverSettings settings;
  settings.l0 = -1.0;
  EXPECT_FALSE(mps::Solver::create(settings, p).ok());
  settings = {};
  settings.surface_beta = 1.5;
  EXPECT_FALSE(mps::Solver::create(settings, p).ok());
  settings = {};
  settings.surface_sheet = 1.5;
  EXPECT_FALSE(mps::Solver::create(settings, p).ok());
  p.x[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(mps::Solver::create(mps::SolverSettings{}, p).ok());
}

// Free-surface fluid particles of a free rows x 30 lattice block at rest (no walls).
int surface_count(int rows, double sheet) {
  mps::Particles p;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < 30; ++c) p.push(ParticleType::fluid, 0.01 * c, 0.01 * r);
  mps::SolverSettings settings;
  settings.surface_sheet = sheet;
  auto s = mps::Solver::create(settings, p);
  EXPECT_TRUE(s.ok()) << s.status().message();
  return s.ok() ? s.value()->last_step().surface_particles : -1;
}

// The sheet rule (issues 3, 4): the middle row of a three-row sheet has n = 0.985 n0, over
// beta, but 6 of its 10 neighbours are on the free surface. At surface_sheet 0.5 it joins
// the free surface; at the default 0.75 it stays in the pressure equation but for the
// second particle from each end (7 of 9 free), and the second row of a thick block (3 of
// its 11 neighbours free), whose pressure holds the surface row up, stays in it too.
TEST(MpsSolver, SheetRuleTakesThinSheetsNotTheSecondRow) {
  const int off3 = surface_count(3, 0.0);
  EXPECT_LT(off3, 3 * 30);  // the middle row, away from the ends, is not free surface by n
  EXPECT_EQ(surface_count(3, 0.5), 3 * 30);
  EXPECT_EQ(surface_count(3, 0.75), off3 + 2);
  EXPECT_EQ(surface_count(6, mps::SolverSettings{}.surface_sheet), surface_count(6, 0.0));
}

TEST(MpsSolver, SingleFluidParticleFalls) {
  auto s = solver_for(box_scene("", "x = [0.04, 0.05]\ny = [0.05, 0.06]"));
  ASSERT_TRUE(s);
  ASSERT_EQ(s->fluid_count(), 1u);
  for (int k = 0; k < 20; ++k) ASSERT_TRUE(s->step().ok());
  const auto& p = s->particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == ParticleType::fluid) {
      // Free fall: a lone particle is free surface, so v = g t exactly.
      EXPECT_NEAR(p.vy[i], -9.81 * s->time(), 1e-9);
      EXPECT_NEAR(p.vx[i], 0.0, 1e-12);
    }
}

TEST(MpsSolver, StillBlockWithoutGravityStaysStill) {
  auto s = solver_for(box_scene("gy = 0.0"));
  ASSERT_TRUE(s);
  const std::vector<double> x0 = s->particles().x, y0 = s->particles().y;
  const std::vector<int> id0 = s->particles().id;
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(s->step().ok());
  EXPECT_LT(max_fluid_speed(*s), 1e-9);
  // Reordering may permute the arrays; compare by id.
  std::vector<double> xs(x0.size()), ys(y0.size());
  for (std::size_t i = 0; i < x0.size(); ++i) {
    xs[static_cast<std::size_t>(id0[i])] = x0[i];
    ys[static_cast<std::size_t>(id0[i])] = y0[i];
  }
  const auto& p = s->particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(p.x[i], xs[static_cast<std::size_t>(p.id[i])], 1e-9);
    EXPECT_NEAR(p.y[i], ys[static_cast<std::size_t>(p.id[i])], 1e-9);
  }
}

// A block compressed to 0.85 l0 spacing, at rest without gravity: the step is chosen at
// dt_max (nothing moves at its start), and the pressure of the compression throws the block
// apart within the step, a velocity change that hardly depends on dt. The tries that end over
// time.courant are redone smaller; every step taken keeps C <= time.courant. With a fixed dt
// nothing is redone.
TEST(MpsSolver, StepOverTheCourantLimitIsRedoneSmaller) {
  mps::Particles block;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) block.push(ParticleType::fluid, 0.0085 * i, 0.0085 * j);
  mps::SolverSettings settings;
  settings.gy = 0.0;
  settings.courant = 0.05;
  auto made = mps::Solver::create(settings, block);
  ASSERT_TRUE(made.ok()) << made.status().message();
  mps::Solver& s = *made.value();
  ASSERT_EQ(s.courant_limit(), 0.05);
  for (int k = 0; k < 10; ++k) {
    const breakwave::Status st = s.step();
    ASSERT_TRUE(st.ok()) << st.message();
    EXPECT_LE(s.last_step().courant, 0.05) << k;
  }
  EXPECT_GT(s.retried_steps(), 0);
  EXPECT_GT(s.max_courant(), 0.0);
  EXPECT_LE(s.max_courant(), 0.05);
  EXPECT_NE(mps::courant_summary(s.courant_limit(), s.max_courant(), s.retried_steps())
                .find("time.courant 0.05"),
            std::string::npos);

  settings.dt = settings.dt_max;
  auto fixed = mps::Solver::create(settings, block);
  ASSERT_TRUE(fixed.ok()) << fixed.status().message();
  EXPECT_EQ(fixed.value()->courant_limit(), 0.0);
  ASSERT_TRUE(fixed.value()->step().ok());
  EXPECT_EQ(fixed.value()->retried_steps(), 0);
  EXPECT_GT(fixed.value()->last_step().courant, 0.05);  // what the limit above stopped
  EXPECT_NE(mps::courant_summary(0.0, fixed.value()->max_courant(), 0).find("fixed dt"),
            std::string::npos);
}

TEST(MpsSolver, PoissonNotConvergedIsClearError) {
  auto s = solver_for(box_scene(""), {"solver.max_iterations=1", "solver.tolerance=1e-14"});
  ASSERT_TRUE(s);
  const breakwave::Status st = s->step();
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("not converged"), std::string::npos) << st.message();
  EXPECT_NE(st.message().find("step 1"), std::string::npos) << st.message();
}

// The only fluid particle leaving the domain is more than max_escaped_fraction (0.01) of
// the fluid: a failure naming the particle.
TEST(MpsSolver, ParticleLeavingDomainIsClearError) {
  mps::Particles p;
  p.push(ParticleType::fluid, 0.0, 0.0);
  p.vx[0] = 10.0;
  mps::SolverSettings settings;
  settings.dt = 0.01;
  settings.domain_min_x = -1.0;
  settings.domain_max_x = 0.5;
  auto s = mps::Solver::create(settings, p);
  ASSERT_TRUE(s.ok());
  breakwave::Status st;
  int steps = 0;
  while (st.ok() && steps < 100) {
    st = s.value()->step();
    ++steps;
  }
  ASSERT_FALSE(st.ok());
  EXPECT_LT(steps, 10);
  EXPECT_NE(st.message().find("left the domain"), std::string::npos) << st.message();
  EXPECT_NE(st.message().find("particle 0"), std::string::npos) << st.message();
}

// One of two fluid particles leaves the domain: it is removed, counted, and the other one
// goes on (with its id) in the later steps.
TEST(MpsSolver, FluidLeavingDomainIsRemovedWithinTheLimit) {
  mps::Particles p;
  p.push(ParticleType::fluid, 0.0, 0.0);
  p.push(ParticleType::fluid, 0.0, 0.3);  // out of reach of the first one's path
  p.vx[0] = 10.0;
  mps::SolverSettings settings;
  settings.dt = 0.01;
  settings.gy = 0.0;
  settings.domain_min_x = -1.0;
  settings.domain_max_x = 0.5;
  settings.max_escaped_fraction = 0.5;
  auto s = mps::Solver::create(settings, p);
  ASSERT_TRUE(s.ok());
  mps::Solver& solver = *s.value();
  int removed_at = -1;
  for (int step = 0; step < 20; ++step) {
    const breakwave::Status st = solver.step();
    ASSERT_TRUE(st.ok()) << st.message();
    if (solver.last_step().escaped > 0) removed_at = step;
  }
  EXPECT_EQ(removed_at, 5);  // x = 0.1 (k + 1) passes 0.5 in the sixth step
  EXPECT_EQ(solver.escaped_count(), 1u);
  EXPECT_EQ(solver.fluid_count(), 1u);
  ASSERT_EQ(solver.particles().size(), 1u);
  EXPECT_EQ(solver.particles().id[0], 1);
  EXPECT_NEAR(solver.particles().y[0], 0.3, 1e-12);
}

TEST(MpsSolver, ParticleStartingOutsideTheDomainIsRejected) {
  mps::Particles p;
  p.push(ParticleType::fluid, 0.0, 0.0);
  mps::SolverSettings settings;
  settings.domain_max_x = -0.5;
  auto s = mps::Solver::create(settings, p);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("outside the domain"), std::string::npos)
      << s.status().message();
}

TEST(MpsSolver, NonFiniteVelocityIsClearError) {
  mps::Particles p;
  p.push(ParticleType::fluid, 0.0, 0.0);
  p.vy[0] = std::numeric_limits<double>::infinity();
  mps::SolverSettings settings;
  settings.dt = 1e-3;
  auto s = mps::Solver::create(settings, p);
  ASSERT_TRUE(s.ok());
  const breakwave::Status st = s.value()->step();
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.message().find("non-finite"), std::string::npos) << st.message();
}

// The collision runs on the list of the last step's positions. A particle that crosses
// more than the list's margin in one step must still be caught: here it starts 4.2 l0 away
// (outside the 3.1 l0 list) and ends 0.2 l0 from a resting one.
TEST(MpsSolver, CollisionFoundAfterAMoveLongerThanTheListMargin) {
  mps::Particles p;
  p.push(ParticleType::fluid, 0.0, 0.0);
  p.push(ParticleType::fluid, 0.042, 0.0);
  p.vx[1] = -4.0;  // 0.04 m in one step of 0.01 s
  mps::SolverSettings settings;
  settings.dt = 0.01;
  settings.gy = 0.0;
  auto s = mps::Solver::create(settings, p);
  ASSERT_TRUE(s.ok());
  ASSERT_TRUE(s.value()->step().ok());
  EXPECT_EQ(s.value()->last_step().collisions, 2);  // the pair, seen from either particle
  const auto& q = s.value()->particles();
  for (std::size_t i = 0; i < q.size(); ++i)
    if (q.id[i] == 0) {
      EXPECT_LT(q.vx[i], 0.0);  // pushed away from the incoming particle
    }
}

#ifdef _OPENMP
namespace {

// Runs a scene for `steps` steps on 1, 2 and 3 threads and expects bitwise equal states.
void expect_same_for_any_thread_count(const std::string& text, int steps) {
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    auto s = solver_for(text, {"solver.reorder_interval=10"});
    for (int k = 0; k < steps && s; ++k) EXPECT_TRUE(s->step().ok());
    return s;
  };
  const int saved = omp_get_max_threads();
  auto one = run(1);
  auto two = run(2);
  auto three = run(3);
  omp_set_num_threads(saved);
  ASSERT_TRUE(one && two && three);
  EXPECT_GT(max_fluid_speed(*one), 0.1);  // the column has started to collapse
  for (const auto* other : {two.get(), three.get()}) {
    const auto& a = one->particles();
    const auto& b = other->particles();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.id[i], b.id[i]);
      ASSERT_EQ(a.x[i], b.x[i]) << "particle " << a.id[i];  // bitwise, not approximately
      ASSERT_EQ(a.y[i], b.y[i]);
      ASSERT_EQ(a.vx[i], b.vx[i]);
      ASSERT_EQ(a.p[i], b.p[i]);
    }
  }
}

}  // namespace

TEST(MpsSolver, ResultDoesNotDependOnThreadCount) {
  expect_same_for_any_thread_count(box_scene("", "x = [0.0, 0.04]\ny = [0.0, 0.08]"), 40);
}

// Large enough (over 1024 particles, many blocks of pairs) for the threaded neighbour
// list and the pair-geometry blocks to split.
TEST(MpsSolver, LargeSceneDoesNotDependOnThreadCount) {
  const std::string text =
      "[physics]\nl0 = 0.01\n[time]\nend = 1.0\n[tank]\nwidth = 0.4\nheight = 0.3\n[[fluid]]\nx = "
      "[0.0, 0.2]\n"
      "y = [0.0, 0.25]\n";
  expect_same_for_any_thread_count(text, 25);
}
#endif
