// G-code reader: a real-world style program (header, modal state, arcs by I/J and by R, inch
// section, incremental section) and the diagnostics of broken lines. Expected positions follow
// from the RS-274/NGC semantics of each block (derived in the comments).
#include "machining/GCodeReader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace vmt::machining {
namespace {

constexpr double kPi = std::numbers::pi;

constexpr const char* kPocketProgram = R"(%
(pocket.nc - generated style header)
N10 G21 G90 G94 G17 G40 G49 G80
N20 G54
N30 T1 M6 (10 mm flat end mill)
N40 S8000 M3 M8
N50 G0 X-10 Y0 Z5
N60 G1 Z-2 F300 ; plunge outside the part
N70 X20 F1200
N80 G3 X30 Y10 I0 J10        (quarter circle, centre 20,10)
N90 G2 X40 Y20 R10           (quarter circle, centre 40,10)
N100 G91 G1 X5 Y-5
N110 G90 G20 G1 X2           (2 inch = 50.8 mm)
N120 G21 G17 G2 X50.8 Y15 I0 J5   (full circle: ends where it starts, centre 50.8,20)
M5 M9
M30
G1 X1000 (after M30: ignored)
)";

TEST(GCodeReader, ReadsARealWorldStyleProgram) {
  const GCodeProgram program = GCodeReader::read(kPocketProgram, "pocket.nc");
  ASSERT_TRUE(program.ok()) << program.errors.front();
  const std::vector<ToolpathMove>& moves = program.toolpath.moves;
  ASSERT_EQ(moves.size(), 8u);
  EXPECT_EQ(moves[0].kind, MoveKind::Rapid);
  EXPECT_EQ(moves[0].tool, 1);
  EXPECT_EQ(moves[0].spindle, SpindleState::Clockwise);
  EXPECT_DOUBLE_EQ(moves[0].spindleSpeed_rpm, 8000.0);
  EXPECT_EQ(moves[1].end_mm, Eigen::Vector3d(-10, 0, -2));
  EXPECT_DOUBLE_EQ(moves[1].feed_mmps, 300.0 / 60.0);
  EXPECT_DOUBLE_EQ(moves[2].feed_mmps, 1200.0 / 60.0);
  EXPECT_EQ(moves[2].line, 9);
  // G3 from (20, 0) to (30, 10) around (20, 10): counter-clockwise quarter, +pi/2.
  EXPECT_EQ(moves[3].kind, MoveKind::Arc);
  EXPECT_NEAR(moves[3].arc.sweep_rad, kPi / 2, 1e-12);
  EXPECT_NEAR((moves[3].arc.pointAt(1.0) - Eigen::Vector3d(30, 10, -2)).norm(), 0.0, 1e-12);
  // Moving counter-clockwise at (30, 10) around (20, 10) is moving along +y, at r * sweep.
  EXPECT_NEAR((moves[3].arc.tangentAt(1.0) - Eigen::Vector3d(0, 10 * kPi / 2, 0)).norm(), 0.0, 1e-12);
  // G2 R10 from (30, 10) to (40, 20): the centre of the clockwise minor arc is (40, 10), -pi/2.
  EXPECT_NEAR(moves[4].arc.centre_W.x(), 40.0, 1e-12);
  EXPECT_NEAR(moves[4].arc.centre_W.y(), 10.0, 1e-12);
  EXPECT_NEAR(moves[4].arc.sweep_rad, -kPi / 2, 1e-12);
  // G91 X5 Y-5 from (40, 20).
  EXPECT_EQ(moves[5].end_mm, Eigen::Vector3d(45, 15, -2));
  // G20 X2: 50.8 mm; Y and Z unchanged.
  EXPECT_NEAR(moves[6].end_mm.x(), 50.8, 1e-12);
  EXPECT_NEAR(moves[6].feed_mmps, 1200.0 / 60.0, 1e-12);  // F was set in mm/min and stays so
  // G2 with end = start: a full clockwise circle.
  EXPECT_NEAR(moves[7].arc.sweep_rad, -2 * kPi, 1e-12);
  EXPECT_NEAR(moves[7].arc.radius(), 5.0, 1e-12);
}

// G18 plane: the arc coordinates are (Z, X), right-handed about +Y. X10 is at angle pi/2 and Z10 at
// angle 0 around the origin, so G2 (clockwise about +Y) from X10 to Z10 sweeps -pi/2 and passes
// through (X, Z) = (10, 10) / sqrt(2).
TEST(GCodeReader, ArcsInTheZXPlane) {
  const GCodeProgram program = GCodeReader::read("G18 G1 X10 F100\nG2 X0 Z10 I-10 K0\n", "zx.nc");
  ASSERT_TRUE(program.ok()) << program.errors.front();
  const ArcMove& arc = program.toolpath.moves[1].arc;
  EXPECT_EQ(arc.planeAxis, 1);
  EXPECT_NEAR(arc.sweep_rad, -kPi / 2, 1e-12);
  EXPECT_NEAR((arc.pointAt(0.5) - Eigen::Vector3d(10 / std::sqrt(2.0), 0, 10 / std::sqrt(2.0))).norm(), 0.0, 1e-12);
}

TEST(GCodeReader, HelicalArcKeepsItsAxialTravel) {
  const GCodeProgram program = GCodeReader::read("G0 X5 Y0 Z0\nG3 X5 Y0 Z-2 I-5 J0 F500\n", "helix.nc");
  ASSERT_TRUE(program.ok());
  EXPECT_NEAR(program.toolpath.moves[1].arc.axialTravel_mm, -2.0, 1e-12);
  EXPECT_NEAR(program.toolpath.moves[1].arc.sweep_rad, 2 * kPi, 1e-12);
}

struct BrokenLine {
  const char* program;
  const char* message;
};

// G4 P<seconds> (RS-274/NGC): a dwell where the tool stands, between two motions; not modal.
TEST(GCodeReader, DwellStandsStill) {
  const GCodeProgram program = GCodeReader::read("G1 X10 F600\nG4 P1.5\nX20\n", "dwell.nc");
  ASSERT_TRUE(program.ok()) << program.errors.front();
  const std::vector<ToolpathMove>& moves = program.toolpath.moves;
  ASSERT_EQ(moves.size(), 3u);
  EXPECT_EQ(moves[1].kind, MoveKind::Dwell);
  EXPECT_EQ(moves[1].dwell_s, 1.5);
  EXPECT_EQ(moves[1].start_mm, moves[1].end_mm);
  EXPECT_EQ(moves[1].end_mm.x(), 10.0);
  EXPECT_EQ(moves[2].kind, MoveKind::Linear);
  EXPECT_EQ(moves[2].end_mm.x(), 20.0);
}

// Rotary axes A, B, C in degrees (RS-274/NGC): absolute under G90, incremental under G91, not
// scaled by G20; a block of rotary words alone is a move.
TEST(GCodeReader, RotaryAxes) {
  const GCodeProgram program = GCodeReader::read("G1 X10 A90 F600\nG91 B-30\nG20 X1 C10\n", "rotary.nc");
  ASSERT_TRUE(program.ok()) << program.errors.front();
  const std::vector<ToolpathMove>& moves = program.toolpath.moves;
  ASSERT_EQ(moves.size(), 3u);
  EXPECT_EQ(moves[0].endRotary_deg, Eigen::Vector3d(90, 0, 0));
  EXPECT_EQ(moves[1].startRotary_deg, Eigen::Vector3d(90, 0, 0));
  EXPECT_EQ(moves[1].endRotary_deg, Eigen::Vector3d(90, -30, 0));
  EXPECT_EQ(moves[1].end_mm, moves[1].start_mm);
  EXPECT_EQ(moves[2].endRotary_deg, Eigen::Vector3d(90, -30, 10));
  EXPECT_NEAR(moves[2].end_mm.x(), 10 + 25.4, 1e-12);
}

TEST(GCodeReader, DiagnosesBrokenLines) {
  const BrokenLine cases[] = {
      {"G0 X0\nG28\n", "bad.nc:2: error: unsupported G code G28"},
      {"G17.1\n", "bad.nc:1: error: unsupported G code G17.1"},
      {"M98\n", "bad.nc:1: error: unsupported M code M98"},
      {"G1 X1.2.3 F100\n", "bad.nc:1: error: malformed number '1.2.3' after word X"},
      {"G1 X F100\n", "bad.nc:1: error: malformed number '' after word X"},
      {"G1 X1 X2 F100\n", "bad.nc:1: error: X given twice in one block"},
      {"G0 G1 X1\n", "bad.nc:1: error: motion code given twice in one block"},
      {"X5\n", "bad.nc:1: error: axis words without a motion mode"},
      {"G1 X5\n", "bad.nc:1: error: feed motion without a feed rate (F)"},
      {"G1 X1 (open comment\n", "bad.nc:1: error: comment '(' is not closed on this line"},
      {"G1 X1 H2 F10\n", "bad.nc:1: error: unsupported word 'H'"},
      {"G1 X1 F-3\n", "bad.nc:1: error: feed rate F must be positive"},
      {"G1 X1 F10\nG2 X3 Y0 I5 J0\n", "bad.nc:2: error: arc end point is not on the circle"},
      {"G1 X1 F10\nG2 X30 Y0 R5\n", "bad.nc:2: error: arc radius R is smaller than half"},
      {"G1 X1 F10\nG2 X1 Y0 R5\n", "bad.nc:2: error: an R arc cannot be a full circle"},
      {"G1 X1 F10\nG2 X3 Y0 K1\n", "bad.nc:2: error: word K is not in the selected plane"},
      {"G1 X1 F10 I3\n", "bad.nc:1: error: I/J/K/R words need an arc motion"},
      {"G1 X1 F10 #\n", "bad.nc:1: error: unexpected character '#'"},
      {"T1e30\n", "bad.nc:1: error: unsupported word 'E'"},
      {"T99999999\n", "bad.nc:1: error: tool number T must be an integer in 0..99999"},
      {"G99999999999\n", "bad.nc:1: error: unsupported G code G1e+11"},
      {"G4\n", "bad.nc:1: error: G4 needs the dwell time P (seconds)"},
      {"G4 P-1\n", "bad.nc:1: error: dwell time P must not be negative"},
      {"G1 X1 F10 P2\n", "bad.nc:1: error: P word without G4 (dwell)"},
      {"G4 P1 X5\n", "bad.nc:1: error: G4 (dwell) cannot move axes in the same block"},
      {"G1 X1 F10\nG2 X3 Y0 I1 J0 A5\n", "bad.nc:2: error: rotary axis words (A, B, C) cannot move with an arc"},
      {"G1 A1 A2 F10\n", "bad.nc:1: error: A given twice in one block"},
  };
  for (const BrokenLine& broken : cases) {
    const GCodeProgram program = GCodeReader::read(broken.program, "bad.nc");
    ASSERT_FALSE(program.ok()) << broken.program;
    EXPECT_EQ(program.errors.front().rfind(broken.message, 0), 0u) << program.errors.front();
  }
}

// Garbage never crashes the reader: random lines over the G-code alphabet, including huge numbers.
TEST(GCodeReader, SurvivesRandomLines) {
  const std::string alphabet = "GMXYZIJKRFSTNPQ0123456789.-+ ()%;#\t";
  unsigned state = 12345;
  const auto next = [&]() { return state = state * 1103515245u + 12345u; };
  std::string text;
  for (int line = 0; line < 3000; ++line) {
    const int length = static_cast<int>(next() % 40);
    for (int c = 0; c < length; ++c) text += alphabet[(next() >> 8) % alphabet.size()];
    text += '\n';
  }
  const GCodeProgram program = GCodeReader::read(text, "random.nc");
  EXPECT_FALSE(program.ok());
}

TEST(GCodeReader, ReportsEveryBrokenLineAndAMissingFile) {
  const GCodeProgram program = GCodeReader::read("G28\nG1 X1 F10\nM99\n", "two.nc");
  ASSERT_EQ(program.errors.size(), 2u);
  EXPECT_EQ(program.toolpath.moves.size(), 1u);
  const GCodeProgram missing = GCodeReader::readFile("/nonexistent/file.nc");
  ASSERT_EQ(missing.errors.size(), 1u);
  EXPECT_EQ(missing.errors[0], "/nonexistent/file.nc: error: cannot open G-code file");
}

}  // namespace
}  // namespace vmt::machining
