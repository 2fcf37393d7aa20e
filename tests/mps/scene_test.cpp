// Scene loading: keys, ranges, overrides, and the particles a scene builds.
#include "breakwave/bake/scene.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>

using namespace breakwave::bake;
using breakwave::bake::mps::ParticleType;

namespace {

const char* kTank = R"(
[physics]
l0 = 0.01
[time]
end = 0.1
[tank]
width = 0.2
height = 0.15
[[fluid]]
x = [0.0, 0.1]
y = [0.0, 0.1]
)";

// The tank with one line added to its [solver] table.
breakwave::Result<Scene> with_solver_line(const std::string& line) {
  return parse_scene(std::string(kTank) + "[solver]\n" + line + "\n", "solver.toml");
}

// A value outside the key's choices or range is an error that names solver.<key>.
void expect_rejected(const std::string& key, const std::string& value) {
  auto bad = with_solver_line(key + " = " + value);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("solver." + key), std::string::npos)
      << bad.status().message();
}

}  // namespace

TEST(MpsScene, ReadsDefaultsAndValues) {
  auto s = parse_scene(kTank, "tank.toml");
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_DOUBLE_EQ(s->solver.l0, 0.01);
  EXPECT_DOUBLE_EQ(s->tank.width, 0.2);
  EXPECT_EQ(s->fluid.size(), 1u);
  EXPECT_EQ(s->solver.source, mps::SourceTerm::mixed);
  EXPECT_DOUBLE_EQ(s->solver.relaxation, 0.05);
  EXPECT_EQ(s->solver.gradient, mps::GradientModel::corrected);
  EXPECT_EQ(s->solver.divergence, mps::DivergenceModel::plain);
  EXPECT_FALSE(s->wavemaker.has_value());
}

TEST(MpsScene, DivergenceModelKey) {
  auto s = with_solver_line("divergence = \"corrected\"");
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->solver.divergence, mps::DivergenceModel::corrected);
  expect_rejected("divergence", "\"exact\"");
}

TEST(MpsScene, GradientModelKey) {
  auto s = with_solver_line("gradient = \"pmin\"");
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_EQ(s->solver.gradient, mps::GradientModel::pmin);
  expect_rejected("gradient", "\"exact\"");
}

TEST(MpsScene, PreconditionerAndEscapeKeys) {
  auto defaults = parse_scene(kTank, "tank.toml");
  ASSERT_TRUE(defaults.ok()) << defaults.status().message();
  EXPECT_EQ(defaults->solver.preconditioner, mps::Preconditioner::modified_incomplete_cholesky);
  EXPECT_DOUBLE_EQ(defaults->solver.max_escaped_fraction, 0.01);
  auto ic = with_solver_line("preconditioner = \"incomplete_cholesky\"");
  ASSERT_TRUE(ic.ok()) << ic.status().message();
  EXPECT_EQ(ic->solver.preconditioner, mps::Preconditioner::incomplete_cholesky);
  expect_rejected("preconditioner", "\"multigrid\"");
  auto escape = with_solver_line("max_escaped_fraction = 0.05");
  ASSERT_TRUE(escape.ok()) << escape.status().message();
  EXPECT_DOUBLE_EQ(escape->solver.max_escaped_fraction, 0.05);
  expect_rejected("max_escaped_fraction", "1.5");
}

TEST(MpsScene, UnknownKeyNamesKeyAndLine) {
  std::string text = std::string(kTank) + "[solver]\ntolerence = 1e-6\n";
  auto s = parse_scene(text, "bad.toml");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("solver.tolerence"), std::string::npos)
      << s.status().message();
  EXPECT_NE(s.status().message().find("bad.toml:13"), std::string::npos) << s.status().message();
}

TEST(MpsScene, OutOfRangeNamesKeyAndLine) {
  std::string text = kTank;
  text.replace(text.find("l0 = 0.01"), 9, "l0 = -0.01");
  auto s = parse_scene(text, "bad.toml");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("physics.l0"), std::string::npos) << s.status().message();
  EXPECT_NE(s.status().message().find("bad.toml:3"), std::string::npos) << s.status().message();
}

TEST(MpsScene, WrongTypeAndBadEnum) {
  auto a = parse_scene(std::string(kTank) + "[solver]\nsource = \"magic\"\n", "a.toml");
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.status().message().find("solver.source"), std::string::npos);
  auto b = parse_scene(std::string(kTank) + "[solver]\nmax_iterations = 1.5\n", "b.toml");
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.status().message().find("must be an integer"), std::string::npos);
  auto c = parse_scene("[tank]\nwidth = 1\nheight = 1\n", "c.toml");
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message().find("fluid"), std::string::npos);
  auto d = parse_scene("this is not toml", "d.toml");
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.status().message().find("d.toml:1"), std::string::npos);
}

TEST(MpsScene, OverridesApplyBeforeValidation) {
  auto s = parse_scene(kTank, "tank.toml",
                       {"solver.tolerance=1e-9", "solver.source=standard", "wavemaker.stroke=0.02",
                        "wavemaker.x=0.05"});
  ASSERT_TRUE(s.ok()) << s.status().message();
  EXPECT_DOUBLE_EQ(s->solver.tolerance, 1e-9);
  EXPECT_EQ(s->solver.source, mps::SourceTerm::standard);
  ASSERT_TRUE(s->wavemaker.has_value());
  EXPECT_DOUBLE_EQ(s->wavemaker->motion.stroke, 0.02);
  auto bad = parse_scene(kTank, "tank.toml", {"physics.l0=5"});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("command line"), std::string::npos)
      << bad.status().message();
  EXPECT_FALSE(parse_scene(kTank, "tank.toml", {"nokey"}).ok());
  EXPECT_FALSE(parse_scene(kTank, "tank.toml", {"physics.l0.x=1"}).ok());
}

TEST(MpsScene, MissingFileIsIoError) {
  auto s = load_scene("/nonexistent/scene.toml");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().code(), breakwave::StatusCode::io_error);
}

TEST(MpsScene, BuildsLatticeWithWallLayers) {
  auto s = parse_scene(kTank, "tank.toml");
  ASSERT_TRUE(s.ok());
  auto built = build_particles(s.value());
  ASSERT_TRUE(built.ok()) << built.status().message();
  const auto& p = built->particles;
  EXPECT_EQ(p.count(ParticleType::fluid), 100u);  // 10 x 10 lattice points in the box
  // Floor below the interior: 2 wall rows and 3 dummy rows under each of the 20 columns.
  int floor_wall = 0, floor_dummy = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.x[i] < 0.0 || p.x[i] > 0.2 || p.y[i] > 0.0) continue;
    (p.type[i] == ParticleType::wall ? floor_wall : floor_dummy)++;
    EXPECT_EQ(p.type[i] == ParticleType::wall, p.y[i] > -0.02) << p.y[i];
  }
  EXPECT_EQ(floor_wall, 40);
  EXPECT_EQ(floor_dummy, 60);
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(p.id[i], static_cast<int>(i));
}

TEST(MpsScene, SlopeAndObstacleRemoveFluid) {
  std::string text = std::string(kTank) +
                     "[[slope]]\npoints = [[0.0, 0.05], [0.1, 0.0]]\n[[obstacle]]\nx = [0.15, "
                     "0.2]\ny = [0.0, 0.02]\n";
  auto s = parse_scene(text, "slope.toml");
  ASSERT_TRUE(s.ok()) << s.status().message();
  auto built = build_particles(s.value());
  ASSERT_TRUE(built.ok());
  const auto& p = built->particles;
  EXPECT_LT(p.count(ParticleType::fluid), 100u);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == ParticleType::fluid) {
      EXPECT_GE(p.y[i], 0.05 * (1.0 - p.x[i] / 0.1));
    }
}

TEST(MpsScene, WavemakerPaddleMoves) {
  auto s = parse_scene(std::string(kTank) + "[wavemaker]\nx = 0.03\nstroke = 0.02\nperiod = 0.5\n",
                       "wm.toml");
  ASSERT_TRUE(s.ok()) << s.status().message();
  auto built = build_particles(s.value());
  ASSERT_TRUE(built.ok());
  ASSERT_EQ(built->motions.size(), 1u);
  int moving = 0;
  for (std::size_t i = 0; i < built->particles.size(); ++i)
    if (built->particles.motion[i] == 0) {
      ++moving;
      EXPECT_LT(built->particles.x[i], 0.03);
    }
  EXPECT_EQ(moving, 15 * 5);  // 15 rows above the floor, 2 wall + 3 dummy layers
  for (std::size_t i = 0; i < built->particles.size(); ++i)
    if (built->particles.type[i] == ParticleType::fluid) {
      EXPECT_GT(built->particles.x[i], 0.03);
    }
  auto bad = parse_scene(std::string(kTank) + "[wavemaker]\nx = 0.005\nstroke = 0.02\n", "wm.toml");
  EXPECT_FALSE(bad.ok());
}

// A box holds the lattice cells whose centres lie in [min, max): edges on multiples of l0
// fill exactly the box; an edge on a particle centre snaps down (the dam column of
// 0.25 m at l0 = 0.02 is 12 columns, 0.24 m, not 13), and the tools are told.
TEST(MpsScene, BoxesFillTheCellsWhoseCentresTheyHold) {
  EXPECT_EQ(cells_across(0.0, 0.25, 0.01).count(), 25);
  EXPECT_EQ(cells_across(0.0, 0.25, 0.02).count(), 12);
  EXPECT_EQ(cells_across(0.06, 0.3, 0.04).begin, 1);    // the tie at the left edge goes down too
  EXPECT_EQ(cells_across(0.0, 0.35, 0.04).count(), 9);  // 8.75 cells: nearest lattice line
  const CellSpan left = cells_across(0.0, 0.1, 0.02), right = cells_across(0.1, 0.2, 0.02);
  EXPECT_EQ(left.end, right.begin);  // boxes sharing an edge share no cell

  const std::string dam =
      "[physics]\nl0 = 0.02\n[time]\nend = 0.1\n[tank]\nwidth = 1.0\nheight = 0.6\n"
      "[[fluid]]\nx = [0.0, 0.25]\ny = [0.0, 0.5]\n";
  auto s = parse_scene(dam, "dam.toml");
  ASSERT_TRUE(s.ok()) << s.status().message();
  auto built = build_particles(s.value());
  ASSERT_TRUE(built.ok());
  double x_max = 0.0, y_max = 0.0;
  for (std::size_t i = 0; i < built->particles.size(); ++i)
    if (built->particles.type[i] == ParticleType::fluid) {
      x_max = std::max(x_max, built->particles.x[i]);
      y_max = std::max(y_max, built->particles.y[i]);
    }
  EXPECT_EQ(built->particles.count(ParticleType::fluid), 12u * 25u);
  EXPECT_NEAR(x_max + 0.01, 0.24, 1e-12);  // the cells end at 0.24, the particles half a cell in
  EXPECT_NEAR(y_max + 0.01, 0.5, 1e-12);
  ASSERT_EQ(s->notes.size(), 1u);
  EXPECT_NE(s->notes[0].find("dam.toml:9: note: fluid[0].x = [0, 0.25] fills [0, 0.24]"),
            std::string::npos)
      << s->notes[0];
  // The default tank's box is on the lattice: no note.
  auto aligned = parse_scene(kTank, "tank.toml");
  ASSERT_TRUE(aligned.ok());
  EXPECT_TRUE(aligned->notes.empty());
}

// physics.l0 = 0.2 on the dam break: a 1 x 2 block. Valid solver input, but a warning
// names the key, its line and the count.
TEST(MpsScene, FluidBlockFewParticlesAcrossIsAWarning) {
  const std::string dam =
      "[physics]\nl0 = 0.2\n[time]\nend = 0.1\n[tank]\nwidth = 1.0\nheight = 0.6\n"
      "[[fluid]]\nx = [0.0, 0.25]\ny = [0.0, 0.5]\n";
  auto s = parse_scene(dam, "dam.toml");
  ASSERT_TRUE(s.ok()) << s.status().message();
  std::string all;
  for (const std::string& n : s->notes) all += n + "\n";
  EXPECT_NE(all.find("dam.toml:9: warning: fluid[0].x = [0, 0.25] fills 1 particle(s) across at "
                     "physics.l0 = 0.2"),
            std::string::npos)
      << all;
  EXPECT_NE(all.find("dam.toml:10: warning: fluid[0].y"), std::string::npos) << all;
  auto fine = parse_scene(dam, "dam.toml", {"physics.l0=0.01"});
  ASSERT_TRUE(fine.ok());
  EXPECT_TRUE(fine->notes.empty());
}

// An output interval under the step put every step's snapshot count into an endless loop
// (1e-300 passed before): refused, naming the key, its line and the step it is under.
TEST(MpsScene, OutputIntervalBelowTheTimeStepIsRefused) {
  auto bad = parse_scene(kTank, "t.toml", {"time.output_interval=1e-300"});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find(
                "time.output_interval = 1e-300 is below the time step (time.dt_max = 0.001)"),
            std::string::npos)
      << bad.status().message();
  const std::string fixed = std::string(kTank).replace(
      std::string(kTank).find("end = 0.1"), 9, "end = 0.1\ndt = 0.002\noutput_interval = 0.001");
  auto under_dt = parse_scene(fixed, "t.toml");
  ASSERT_FALSE(under_dt.ok());
  EXPECT_NE(under_dt.status().message().find(
                "t.toml:7: time.output_interval = 0.001 is below the time step (time.dt = 0.002)"),
            std::string::npos)
      << under_dt.status().message();
  EXPECT_TRUE(parse_scene(kTank, "t.toml", {"time.output_interval=0.001"}).ok());
}

// A slope point at NaN was dropped without a word, at inf it failed at the end of a bake.
TEST(MpsScene, SlopePointsMustBeFinite) {
  for (const char* value : {"nan", "inf", "-inf"}) {
    const std::string text = std::string(kTank) + "[[slope]]\npoints = [[0.0, 0.05], [0.05, " +
                             value + "], [0.1, 0.0]]\n";
    auto s = parse_scene(text, "slope.toml");
    ASSERT_FALSE(s.ok()) << value;
    EXPECT_NE(
        s.status().message().find("slope.toml:13: slope[0].points entries must be finite [x, y]"),
        std::string::npos)
        << s.status().message();
  }
}

// [scene] name names the outputs: a file stem or an error naming the key and line.
TEST(MpsScene, SceneNameMustBeAFileStem) {
  for (const char* name :
       {"../x", "/tmp/x", "", ".", "..", ".hidden", "a b", "tab\\t", "esc\\u001b[2J"}) {
    auto s = parse_scene(std::string("[scene]\nname = \"") + name + "\"\n" + kTank, "n.toml");
    ASSERT_FALSE(s.ok()) << name;
    EXPECT_NE(s.status().message().find("n.toml:2: scene.name = "), std::string::npos)
        << s.status().message();
    EXPECT_NE(s.status().message().find("must be a file stem"), std::string::npos)
        << s.status().message();
    EXPECT_EQ(s.status().message().find('\x1b'), std::string::npos)
        << "the message carries the escape";
  }
  for (const char* name : {"beach", "dam-break_2.v1", "A"}) {
    auto s = parse_scene(std::string("[scene]\nname = \"") + name + "\"\n" + kTank, "n.toml");
    EXPECT_TRUE(s.ok()) << s.status().message();
  }
}

// A scene file is a regular file of at most 1 MiB: a FIFO is refused without blocking.
TEST(MpsScene, SceneFileMustBeARegularFileOfBoundedSize) {
  const std::string dir = ::testing::TempDir();
  const std::string fifo = dir + "/scene_fifo_" + std::to_string(::getpid());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto s = load_scene(fifo);
  ::unlink(fifo.c_str());
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().message(), fifo + ": not a regular file (a FIFO); a scene is a TOML file");
  const std::string big = dir + "/scene_big_" + std::to_string(::getpid()) + ".toml";
  {
    std::ofstream out(big);
    out << kTank << "#" << std::string(kMaxSceneBytes, 'x') << "\n";
  }
  auto b = load_scene(big);
  ::unlink(big.c_str());
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.status().message().find("larger than a scene file may be (1048576)"),
            std::string::npos)
      << b.status().message();
}
