// Every class of bad input tried through the real binary: its exit code (2 bad input, 3 a
// run that fails) and one line naming the file, key and problem; never 1 (internal error)
// nor a signal. With SKIDPAD_BAD_INPUT_TABLE=<file> set, the cases and the messages the
// binary printed are written there as the markdown table of README.md.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "cli_support.hpp"

namespace skidpad::test {
namespace {

struct Case {
  const char* what;     // the input class, for the README table
  const char* args;     // after "skidpad"; {s} paper scenario, {m} MuJoCo scenario, {d} dir
  int status;           // expected exit status
  const char* message;  // expected in the one line on stderr
};

// Fixtures: files the cases name, written into the test's directory.
const char* const broken_mjcf = "<mujoco><worldbody><body></mujoco>";

const Case cases[] = {
    // The scenario file and --set.
    {"missing scenario file", "run missing.toml", 2, "missing.toml: cannot open the scenario file"},
    {"TOML syntax error", "run {d}/syntax.toml", 2, "syntax.toml:1:"},
    {"unknown key (suggestion)", "run {s} --set controller.lamda1=2", 2, "did you mean 'controller.lambda1'"},
    {"unknown section in the file", "run {d}/extra.toml", 2, "extra.toml: extra.x: unknown key"},
    {"wrong type", "run {s} --set controller.te=fast", 2, "--set: controller.te: expected a number"},
    {"malformed --set", "run {s} --set bogus", 2, "--set bogus: expected section.key=value"},
    {"--set a table onto a value key", "run {s} --set name.x=1", 2, "name: expected a string"},
    {"NaN", "run {s} --set initial.x=nan", 2, "--set: initial.x: must be finite"},
    {"unknown plant", "run {s} --plant gazebo", 2, "simulation.plant: expected \"paper\" or \"mujoco\""},
    {"unknown controller", "run {s} --controller pid", 2, "controller.type: unknown controller 'pid'"},
    {"missing argument", "run", 2, "scenario is required"},
    {"unknown option", "run {s} --frobnicate", 2, "--frobnicate"},
    // Bounds.
    {"te = 0", "run {s} --set controller.te=0", 2, "controller.te: must be finite and > 0"},
    {"te tiny (1e-300)", "run {s} --set controller.te=1e-300 --set simulation.step=1e-300", 2,
     "controller.te: must be in [1e-06, 1] s (1e-300)"},
    {"te huge", "run {s} --set controller.te=50", 2, "controller.te: must be in [1e-06, 1] s (50)"},
    {"duration < 0", "run {s} --set simulation.duration=-1", 2, "simulation.duration: must be finite and > 0"},
    {"duration huge", "run {s} --set simulation.duration=1e12", 2,
     "simulation.duration: must be in [0, 86400] s (1e+12)"},
    {"too many controller periods", "run {s} --set simulation.duration=3000 --set controller.te=1e-4", 2,
     "simulation.duration: 3000 s is 3e+07 periods of controller.te"},
    {"step = 0", "run {s} --set simulation.step=0", 2, "simulation.step: must be finite and > 0"},
    {"step tiny", "run {s} --set simulation.step=1e-9 --set controller.te=1e-6 --set simulation.duration=1", 2,
     "simulation.step: must be in [1e-07, 1] s (1e-09)"},
    {"step does not divide te", "run {s} --set simulation.step=0.003", 2, "simulation.step: must divide controller.te"},
    {"noslip_iterations huge", "run {m} --set mujoco.noslip_iterations=99999999999", 2,
     "mujoco.noslip_iterations: must be in [0, 1000] (99999999999)"},
    {"noslip_iterations < 0", "run {m} --set mujoco.noslip_iterations=-1", 2, "mujoco.noslip_iterations: must be in [0, 1000] (-1)"},
    {"MuJoCo timestep tiny", "run {m} --set mujoco.timestep=1e-9 --set controller.te=1e-6 --set simulation.duration=1", 2,
     "mujoco.timestep: must be in [1e-07, 1] s (1e-09)"},
    {"MuJoCo timestep does not divide te", "run {m} --set mujoco.timestep=0.003", 2,
     "mujoco.timestep: must divide controller.te (timestep = 0.003, te = 0.01)"},
    {"--mu count huge", "sweep {m} --mu 0.1:0.8:1000000000", 2, "--mu 0.1:0.8:1000000000: count must be <= 10000"},
    {"--mu count 1", "sweep {m} --mu 0.1:0.8:1", 2, "count must be >= 2"},
    {"--mu negative", "sweep {m} --mu=-0.1,0.5", 2, "friction must be >= 0"},
    {"--mu reversed range", "sweep {m} --mu 0.8:0.1:5", 2, "start must be below stop"},
    {"--vary unknown key", "sweep {m} --mu 0.5,0.8 --vary robot.mass=30,40", 2, "--vary robot.mass: unknown key"},
    {"sweep grid too large", "sweep {m} --mu 0:1:10000 --vary robot.m=30:40:10000", 2, "the grid has more than 1e+06 points"},
    // Gains and physical values.
    {"twisting gain condition", "run {s} --set controller.K2=3", 2, "controller.lambda_m2: lambda_m2 > K2 violated"},
    {"smc1 sampled condition", "run {s} --controller smc1 --set controller.smc1.phi=0.001", 2, "controller.smc1.phi: te k / phi < 2 violated"},
    {"slope too steep", "run {m} --set mujoco.slope=1.2", 2, "mujoco.slope: must be in [0, pi/3] rad"},
    {"solimp out of range", "run {m} --set mujoco.solimp=[0.9,1.5,0.001,0.5,2]", 2, "mujoco.solimp[1]: must be in (0, 1)"},
    {"patch with an unknown field", "run {m} --set mujoco.patches=[{shape=\\\"disc\\\",size=1}]", 2,
     "mujoco.patches[0].size: unknown key (a patch has shape, x, y, theta, length, width, radius, mu, mu_right)"},
    {"odd image width", "run {m} --render --width 161 --set simulation.duration=1", 2, "render.width"},
    // The reference.
    {"segments and v_yr together", "run {s} --set reference.segments=[{duration=1,v_yr=1,v_thetar=0}]", 2,
     "reference.segments: give either reference.segments or reference.v_yr"},
    {"segment of zero duration", "run {m} --set reference.segments=[{duration=0,v_yr=1,v_thetar=0}]", 2,
     "reference.segments[0].duration: must be > 0"},
    {"reference.csv missing", "run {d}/csv.toml --set reference.csv=\\\"none.csv\\\"", 2, "reference.csv: no file '"},
    {"reference.csv header", "run {d}/csv.toml --set reference.csv=\\\"header.csv\\\"", 2, "line 1: the header must be exactly t,v_yr,v_thetar"},
    {"reference.csv extra column", "run {d}/csv.toml --set reference.csv=\\\"columns.csv\\\"", 2, "line 3: more than 3 columns"},
    {"reference.csv not a number", "run {d}/csv.toml --set reference.csv=\\\"text.csv\\\"", 2,
     "line 3, column 2 (v_yr): expected a number, got 'fast'"},
    {"reference.csv trailing junk", "run {d}/csv.toml --set reference.csv=\\\"junk.csv\\\"", 2,
     "line 3, column 3 (v_thetar): expected a number, got '0.1;'"},
    {"reference.csv t not increasing", "run {d}/csv.toml --set reference.csv=\\\"order.csv\\\"", 2,
     "line 4, column 1 (t): must increase strictly (1 after 2)"},
    {"reference.csv one row", "run {d}/csv.toml --set reference.csv=\\\"one.csv\\\"", 2, "at least 2 rows are needed, got 1"},
    // The MuJoCo model.
    {"model file missing", "run {m} --set mujoco.model=\\\"none.xml\\\"", 2, "mujoco.model: no file '"},
    {"broken MJCF", "run {d}/model.toml --set mujoco.model=\\\"broken.xml\\\"", 2, "broken.xml: "},
    {"model without a required sensor", "run {d}/model.toml --set mujoco.model=\\\"no_gyro.xml\\\"", 2,
     "no_gyro.xml: no gyro sensor named 'N_gyro'"},
    {"sensor on the wrong site", "run {d}/model.toml --set mujoco.model=\\\"vel_on_M.xml\\\"", 2,
     "sensor 'N_vel' must be attached to site 'N' (it is on site 'M')"},
    {"model without a motor", "run {d}/model.toml --set mujoco.model=\\\"no_motor.xml\\\"", 2,
     "no actuator named 'right_motor'"},
    {"RK4 integrator", "run {d}/model.toml --set mujoco.model=\\\"rk4.xml\\\"", 2, "integrator RK4 is not supported"},
    {"wheel radius disagrees", "run {m} --set robot.r=0.3", 2, "robot.r: must equal the wheel radius"},
    {"mass below the wheels'", "run {m} --set robot.m=3", 2, "robot.m: must exceed the wheels' mass"},
    {"contact overflow at rest", "run {d}/model.toml --set mujoco.model=\\\"nconmax.xml\\\"", 2,
     "at rest before t = 0: Pre-allocated contact buffer is full"},
    {"constraint overflow at rest", "run {d}/model.toml --set mujoco.model=\\\"njmax.xml\\\"", 2,
     "at rest before t = 0: Pre-allocated constraint buffer is full"},
    {"MuJoCo error (stack overflow)", "run {d}/model.toml --set mujoco.model=\\\"nstack.xml\\\"", 2,
     "at rest before t = 0: MuJoCo error: "},
    // Runs that fail.
    {"contact overflow during the run", "run {d}/model.toml --set mujoco.model=\\\"obstacle.xml\\\"", 3,
     "Pre-allocated contact buffer is full"},
    {"diverging run", "run {s} --set controller.lambda_m1=1e300 --set controller.lambda_M1=1e307", 3,
     "state became non-finite"},
};

std::string unicycle_with(const std::string& from, const std::string& to) {
  std::string xml = slurp(std::string(SKIDPAD_SOURCE_DIR) + "/models/unicycle.xml");
  const auto at = xml.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return xml.replace(at, from.size(), to);
}

class BadInput : public CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    const std::string paper = slurp(scenario_path("paper-straight"));
    std::ofstream(dir_ / "s.toml") << paper;
    std::ofstream(dir_ / "m.toml") << slurp(scenario_path("tight-circle"));
    std::ofstream(dir_ / "syntax.toml") << "x = [\n";
    std::ofstream(dir_ / "extra.toml") << paper << "[extra]\nx = 1\n";
    // A short MuJoCo run on the straight line: the obstacle stands in its way at y = 3 m.
    std::string model = paper;
    model.replace(model.find("duration = 30.0"), 15, "duration = 5.0");
    model.replace(model.find("plant = \"paper\""), 15, "plant = \"mujoco\"");
    std::ofstream(dir_ / "model.toml") << model;
    std::ofstream(dir_ / "csv.toml") << "[simulation]\nduration = 2.0\n";
    std::ofstream(dir_ / "header.csv") << "t,v,w\n0,1,0\n1,1,0\n";
    std::ofstream(dir_ / "columns.csv") << "t,v_yr,v_thetar\n0,1,0\n1,1,0,5\n";
    std::ofstream(dir_ / "text.csv") << "t,v_yr,v_thetar\n0,1,0\n1,fast,0\n";
    std::ofstream(dir_ / "junk.csv") << "t,v_yr,v_thetar\n0,1,0\n1,1,0.1;\n";
    std::ofstream(dir_ / "order.csv") << "t,v_yr,v_thetar\n0,1,0\n2,1,0\n1,1,0\n";
    std::ofstream(dir_ / "one.csv") << "t,v_yr,v_thetar\n0,1,0\n";
    std::ofstream(dir_ / "broken.xml") << broken_mjcf;
    std::ofstream(dir_ / "no_gyro.xml") << unicycle_with("name=\"N_gyro\"", "name=\"gyro\"");
    std::ofstream(dir_ / "vel_on_M.xml")
        << unicycle_with("<velocimeter name=\"N_vel\" site=\"N\"/>", "<velocimeter name=\"N_vel\" site=\"M\"/>");
    std::ofstream(dir_ / "no_motor.xml") << unicycle_with("name=\"right_motor\"", "name=\"motor2\"");
    std::ofstream(dir_ / "rk4.xml") << unicycle_with("integrator=\"Euler\"", "integrator=\"RK4\"");
    std::ofstream(dir_ / "nconmax.xml") << unicycle_with("nconmax=\"20\"", "nconmax=\"2\"");
    std::ofstream(dir_ / "njmax.xml") << unicycle_with("njmax=\"120\"", "njmax=\"3\"");
    std::ofstream(dir_ / "nstack.xml") << unicycle_with("<size ", "<size nstack=\"300\" ");
    std::string obstacle = unicycle_with("nconmax=\"20\"", "nconmax=\"3\"");
    obstacle.insert(obstacle.find("</worldbody>"),
                    "<geom name=\"kerb\" type=\"box\" pos=\"0 3 0.05\" size=\"3 0.1 0.05\"/>\n");
    std::ofstream(dir_ / "obstacle.xml") << obstacle;
  }

  std::string expand(std::string args) const {
    const std::pair<std::string, std::string> subs[] = {
        {"{s}", (dir_ / "s.toml").string()}, {"{m}", (dir_ / "m.toml").string()}, {"{d}", dir_.string()}};
    for (const auto& [from, to] : subs)
      for (std::size_t at; (at = args.find(from)) != std::string::npos;) args.replace(at, from.size(), to);
    return args;
  }
};

TEST_F(BadInput, EveryCaseExitsWithItsCodeAndOneLine) {
  std::ofstream table;
  if (const char* path = std::getenv("SKIDPAD_BAD_INPUT_TABLE")) {
    table.open(path);
    table << "| # | input | exit | message (stderr) |\n| --- | --- | --- | --- |\n";
  }
  int n = 0;
  for (const Case& c : cases) {
    const std::string args = expand(c.args);
    fs::remove_all(dir_ / "result");
    const Outcome o = run(args + " --out result");
    EXPECT_EQ(o.status, c.status) << c.what << ": skidpad " << args << "\n" << o.err;
    EXPECT_NE(o.err.find(c.message), std::string::npos) << c.what << ":\n" << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << c.what << ":\n" << o.err;
    if (c.status == 2) EXPECT_FALSE(fs::exists(dir_ / "result")) << c.what;
    if (table.is_open()) {
      std::string line = o.err.substr(0, o.err.find('\n'));
      line = std::regex_replace(line, std::regex(dir_.string() + "/?"), "");
      line = std::regex_replace(line, std::regex("\\|"), "\\|");
      std::string shown = std::regex_replace(std::string(c.args), std::regex("\\\\\""), "\"");
      table << "| " << ++n << " | " << c.what << ": `skidpad " << shown << "` | " << o.status
            << " | " << line << " |\n";
    }
  }
  EXPECT_GE(std::size(cases), 40u);
}

// A log.csv that cannot grow (a 100 KiB file size limit, so write() fails with EFBIG as on a
// full disk) stops the run, whose log is written on a thread of its own, with exit 4, one
// line naming the file, and nothing left under the output's name.
TEST_F(BadInput, ALogThatCannotBeWrittenStopsTheRunAndLeavesNothing) {
  const std::string cmd = "cd '" + dir_.string() + "' && sh -c 'trap \"\" XFSZ; ulimit -f 100; exec \"" +
                          SKIDPAD_BINARY + "\" run " + scenario_path("paper-circle") +
                          " --plant mujoco --set simulation.duration=30 --out result' >out.txt 2>err.txt";
  const int raw = std::system(cmd.c_str());
  const std::string err = slurp(dir_ / "err.txt");
  EXPECT_EQ(WEXITSTATUS(raw), 4) << err;
  EXPECT_NE(err.find("log.csv: write failed (File too large)"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(dir_ / "result"));
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".result"), std::string::npos) << e.path();
}

}  // namespace
}  // namespace skidpad::test
