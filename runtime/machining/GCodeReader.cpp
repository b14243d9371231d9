// GCodeReader: a line-by-line interpreter of the milling subset of RS-274 (see the header).
//
// Each line is split into words (letter + number) with comments stripped, checked (known letters,
// no duplicates, one code per modal group), then executed against the modal state. A bad line
// produces a diagnostic and no motion, and reading continues with the next line.
#include "machining/GCodeReader.h"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

namespace vmt::machining {

namespace {

constexpr double kInch_mm = 25.4;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Allowed difference between the start and end radius of an I/J/K arc: 2 um, or 0.01 % of the radius.
constexpr double kArcRadiusTolerance_mm = 0.002;
constexpr double kArcRadiusRelativeTolerance = 1e-4;

struct Word {
  char letter;
  double value;
};

/// A line split into words, or the reason it could not be.
struct SplitLine {
  std::vector<Word> words;
  std::string error;
};

SplitLine splitWords(std::string_view line) {
  SplitLine result;
  std::size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    if (c == ' ' || c == '\t' || c == '\r') {
      ++i;
    } else if (c == '(') {
      const std::size_t close = line.find(')', i);
      if (close == std::string_view::npos) {
        result.error = "comment '(' is not closed on this line";
        return result;
      }
      i = close + 1;
    } else if (c == ';') {
      break;
    } else if (std::isalpha(static_cast<unsigned char>(c))) {
      const char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      ++i;
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      std::size_t end = i;
      if (end < line.size() && (line[end] == '+' || line[end] == '-')) ++end;
      while (end < line.size() && (std::isdigit(static_cast<unsigned char>(line[end])) || line[end] == '.')) ++end;
      const std::string_view number = line.substr(i, end - i);
      std::string_view digits = number;
      if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
      double value = 0.0;
      const auto [parsedEnd, status] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
      if (digits.empty() || status != std::errc() || parsedEnd != digits.data() + digits.size()) {
        result.error = "malformed number '" + std::string(number) + "' after word " + letter;
        return result;
      }
      result.words.push_back({letter, value});
      i = end;
    } else {
      result.error = std::string("unexpected character '") + c + "'";
      return result;
    }
  }
  return result;
}

/// The value as a code or tool number in 0..99999, or -1 if it is not such an integer.
int integerCode(double value) {
  const double rounded = std::round(value);
  if (std::abs(value - rounded) > 1e-9 || rounded < 0.0 || rounded > 99999.0) return -1;
  return static_cast<int>(rounded);
}

std::string formatCode(char letter, double value) {
  std::ostringstream out;
  out << letter << value;
  return out.str();
}

/// The words of one block, sorted by role.
struct Block {
  std::optional<int> motion;        // 0..3
  std::optional<int> planeAxis;     // 2: G17, 1: G18, 0: G19
  std::optional<bool> inches;
  std::optional<bool> incremental;
  std::optional<SpindleState> spindle;
  bool toolChange = false;
  bool programEnd = false;
  std::array<std::optional<double>, 3> axes;     // X Y Z
  std::array<std::optional<double>, 3> rotary;   // A B C, degrees
  std::array<std::optional<double>, 3> offsets;  // I J K
  std::optional<double> radius;                  // R
  std::optional<double> feed;                    // F
  std::optional<double> spindleSpeed;            // S
  std::optional<int> tool;                       // T
  std::optional<bool> dwell;                     // G4
  std::optional<double> dwellTime;               // P, seconds
};

class Interpreter {
 public:
  explicit Interpreter(const std::string& fileName) : fileName_(fileName) {}

  void readLine(std::string_view text, int lineNumber) {
    if (ended_) return;
    line_ = lineNumber;
    const std::size_t first = text.find_first_not_of(" \t\r");
    if (first == std::string_view::npos || text.substr(first, 1) == "%") return;
    const SplitLine split = splitWords(text);
    if (!split.error.empty()) return error(split.error);
    Block block;
    if (!classify(split.words, block)) return;
    execute(block);
  }

  GCodeProgram& program() { return program_; }

 private:
  void error(const std::string& message) {
    program_.errors.push_back(fileName_ + ":" + std::to_string(line_) + ": error: " + message);
  }

  bool fail(const std::string& message) {
    error(message);
    return false;
  }

  template <class T>
  bool setOnce(std::optional<T>& slot, T value, const std::string& what) {
    if (slot) {
      error(what + " given twice in one block (same modal group or repeated word)");
      return false;
    }
    slot = value;
    return true;
  }

  bool classifyG(double value, Block& block) {
    const int code = integerCode(value);
    switch (code) {
      case 0: case 1: case 2: case 3: return setOnce(block.motion, code, "motion code");
      case 4: return setOnce(block.dwell, true, "dwell (G4)");
      case 17: return setOnce(block.planeAxis, 2, "plane selection");
      case 18: return setOnce(block.planeAxis, 1, "plane selection");
      case 19: return setOnce(block.planeAxis, 0, "plane selection");
      case 20: return setOnce(block.inches, true, "units");
      case 21: return setOnce(block.inches, false, "units");
      case 90: return setOnce(block.incremental, false, "distance mode");
      case 91: return setOnce(block.incremental, true, "distance mode");
      case 94: case 54: case 40: case 49: case 80: return true;
      default:
        error("unsupported G code " + formatCode('G', value));
        return false;
    }
  }

  bool classifyM(double value, Block& block) {
    switch (integerCode(value)) {
      case 3: return setOnce(block.spindle, SpindleState::Clockwise, "spindle code");
      case 4: return setOnce(block.spindle, SpindleState::CounterClockwise, "spindle code");
      case 5: return setOnce(block.spindle, SpindleState::Off, "spindle code");
      case 6: block.toolChange = true; return true;
      case 2: case 30: block.programEnd = true; return true;
      case 7: case 8: case 9: return true;
      default:
        error("unsupported M code " + formatCode('M', value));
        return false;
    }
  }

  bool classify(const std::vector<Word>& words, Block& block) {
    for (const Word& word : words) {
      const std::string name(1, word.letter);
      bool ok = true;
      switch (word.letter) {
        case 'G': ok = classifyG(word.value, block); break;
        case 'M': ok = classifyM(word.value, block); break;
        case 'N': break;
        case 'X': case 'Y': case 'Z': ok = setOnce(block.axes[word.letter - 'X'], word.value, name); break;
        case 'A': case 'B': case 'C': ok = setOnce(block.rotary[word.letter - 'A'], word.value, name); break;
        case 'I': case 'J': case 'K': ok = setOnce(block.offsets[word.letter - 'I'], word.value, name); break;
        case 'R': ok = setOnce(block.radius, word.value, name); break;
        case 'F':
          if (!(word.value > 0.0)) {
            error("feed rate F must be positive");
            return false;
          }
          ok = setOnce(block.feed, word.value, name);
          break;
        case 'S':
          if (word.value < 0.0) {
            error("spindle speed S must not be negative");
            return false;
          }
          ok = setOnce(block.spindleSpeed, word.value, name);
          break;
        case 'P':
          if (!(word.value >= 0.0)) {
            error("dwell time P must not be negative");
            return false;
          }
          ok = setOnce(block.dwellTime, word.value, name);
          break;
        case 'T':
          if (integerCode(word.value) < 0) {
            error("tool number T must be an integer in 0..99999");
            return false;
          }
          ok = setOnce(block.tool, integerCode(word.value), name);
          break;
        default:
          error(std::string("unsupported word '") + word.letter + "'");
          return false;
      }
      if (!ok) return false;
    }
    return true;
  }

  void execute(const Block& block) {
    if (block.planeAxis) planeAxis_ = *block.planeAxis;
    if (block.inches) inches_ = *block.inches;
    if (block.incremental) incremental_ = *block.incremental;
    const double scale = inches_ ? kInch_mm : 1.0;
    if (block.feed) feed_mmpm_ = *block.feed * scale;
    if (block.spindleSpeed) spindleSpeed_rpm_ = *block.spindleSpeed;
    if (block.tool) pendingTool_ = *block.tool;
    if (block.toolChange) tool_ = pendingTool_;
    if (block.spindle) spindle_ = *block.spindle;
    if (block.motion) motion_ = *block.motion;
    if (block.dwell || block.dwellTime) return dwell(block);
    move(block, scale);
    if (block.programEnd) ended_ = true;
  }

  // G4 P<seconds> (RS-274/NGC): the axes stand still; non-modal, no axis words in its block.
  void dwell(const Block& block) {
    if (!block.dwell) return error("P word without G4 (dwell)");
    if (!block.dwellTime) return error("G4 needs the dwell time P (seconds)");
    if (block.axes[0] || block.axes[1] || block.axes[2] || block.rotary[0] || block.rotary[1] || block.rotary[2])
      return error("G4 (dwell) cannot move axes in the same block");
    ToolpathMove dwellMove;
    dwellMove.kind = MoveKind::Dwell;
    dwellMove.start_mm = dwellMove.end_mm = position_;
    dwellMove.startRotary_deg = dwellMove.endRotary_deg = rotary_deg_;
    dwellMove.dwell_s = *block.dwellTime;
    dwellMove.spindleSpeed_rpm = spindleSpeed_rpm_;
    dwellMove.spindle = spindle_;
    dwellMove.tool = tool_;
    dwellMove.line = line_;
    program_.toolpath.moves.push_back(dwellMove);
    if (block.programEnd) ended_ = true;
  }

  void move(const Block& block, double scale) {
    const bool hasRotary = block.rotary[0] || block.rotary[1] || block.rotary[2];
    const bool hasAxes = block.axes[0] || block.axes[1] || block.axes[2] || hasRotary;
    const bool hasArcWords = block.offsets[0] || block.offsets[1] || block.offsets[2] || block.radius;
    const bool arc = motion_ == 2 || motion_ == 3;
    if (hasArcWords && !arc) return error("I/J/K/R words need an arc motion (G2 or G3)");
    if (hasRotary && arc) return error("rotary axis words (A, B, C) cannot move with an arc (G2 or G3)");
    if (!hasAxes && !(arc && hasArcWords)) return;
    if (motion_ < 0) return error("axis words without a motion mode (G0, G1, G2 or G3)");
    if (motion_ != 0 && feed_mmpm_ <= 0.0) return error("feed motion without a feed rate (F)");
    ToolpathMove toolpathMove;
    toolpathMove.start_mm = position_;
    toolpathMove.end_mm = position_;
    for (int axis = 0; axis < 3; ++axis)
      if (block.axes[axis])
        toolpathMove.end_mm[axis] = (incremental_ ? position_[axis] : 0.0) + *block.axes[axis] * scale;
    // Rotary axes in degrees, not scaled by G20.
    toolpathMove.startRotary_deg = toolpathMove.endRotary_deg = rotary_deg_;
    for (int axis = 0; axis < 3; ++axis)
      if (block.rotary[axis]) toolpathMove.endRotary_deg[axis] = (incremental_ ? rotary_deg_[axis] : 0.0) + *block.rotary[axis];
    toolpathMove.kind = motion_ == 0 ? MoveKind::Rapid : arc ? MoveKind::Arc : MoveKind::Linear;
    toolpathMove.feed_mmps = motion_ == 0 ? 0.0 : feed_mmpm_ / 60.0;
    toolpathMove.spindleSpeed_rpm = spindleSpeed_rpm_;
    toolpathMove.spindle = spindle_;
    toolpathMove.tool = tool_;
    toolpathMove.line = line_;
    if (arc && !arcGeometry(block, scale, toolpathMove)) return;
    program_.toolpath.moves.push_back(toolpathMove);
    position_ = toolpathMove.end_mm;
    rotary_deg_ = toolpathMove.endRotary_deg;
  }

  // Centre and signed sweep of a G2/G3 move in the selected plane; axes (first, second) of the plane
  // are (planeAxis + 1, planeAxis + 2) mod 3, right-handed about the plane normal.
  bool arcGeometry(const Block& block, double scale, ToolpathMove& toolpathMove) {
    const int first = (planeAxis_ + 1) % 3;
    const int second = (planeAxis_ + 2) % 3;
    const bool counterClockwise = motion_ == 3;
    const Eigen::Vector2d start(toolpathMove.start_mm[first], toolpathMove.start_mm[second]);
    const Eigen::Vector2d end(toolpathMove.end_mm[first], toolpathMove.end_mm[second]);
    const bool hasOffsets = block.offsets[0] || block.offsets[1] || block.offsets[2];
    if (hasOffsets && block.radius) return fail("arc with both R and I/J/K");
    if (!hasOffsets && !block.radius) return fail("arc without I/J/K or R");
    const bool closed = (end - start).norm() < 1e-9;
    Eigen::Vector2d centre;
    if (hasOffsets) {
      if (block.offsets[planeAxis_])
        return fail(std::string("word ") + char('I' + planeAxis_) + " is not in the selected plane");
      centre = start + scale * Eigen::Vector2d(block.offsets[first].value_or(0.0), block.offsets[second].value_or(0.0));
      const double startRadius = (start - centre).norm();
      const double endRadius = (end - centre).norm();
      if (startRadius < 1e-9) return fail("arc radius is zero");
      if (std::abs(startRadius - endRadius) > std::max(kArcRadiusTolerance_mm, kArcRadiusRelativeTolerance * startRadius)) {
        std::ostringstream message;
        message << "arc end point is not on the circle (radius " << startRadius << " mm at the start, " << endRadius
                << " mm at the end)";
        return fail(message.str());
      }
    } else {
      if (closed) return fail("an R arc cannot be a full circle; use I/J/K");
      const double radius = *block.radius * scale;
      const double chord = (end - start).norm();
      if (std::abs(radius) < 0.5 * chord - kArcRadiusTolerance_mm)
        return fail("arc radius R is smaller than half the distance to the end point");
      const Eigen::Vector2d along = (end - start) / chord;
      const Eigen::Vector2d left(-along.y(), along.x());
      const double height = std::sqrt(std::max(0.0, radius * radius - 0.25 * chord * chord));
      const double side = (counterClockwise ? 1.0 : -1.0) * (radius > 0.0 ? 1.0 : -1.0);
      centre = 0.5 * (start + end) + side * height * left;
    }
    const double startAngle = std::atan2(start.y() - centre.y(), start.x() - centre.x());
    const double endAngle = std::atan2(end.y() - centre.y(), end.x() - centre.x());
    double sweep = endAngle - startAngle;
    if (counterClockwise) {
      while (sweep <= 1e-12) sweep += kTwoPi;
      if (closed) sweep = kTwoPi;
    } else {
      while (sweep >= -1e-12) sweep -= kTwoPi;
      if (closed) sweep = -kTwoPi;
    }
    ArcMove& arc = toolpathMove.arc;
    arc.startTip_W = toolpathMove.start_mm;
    arc.centre_W = toolpathMove.start_mm;
    arc.centre_W[first] = centre.x();
    arc.centre_W[second] = centre.y();
    arc.sweep_rad = sweep;
    arc.planeAxis = planeAxis_;
    arc.axialTravel_mm = toolpathMove.end_mm[planeAxis_] - toolpathMove.start_mm[planeAxis_];
    return true;
  }

  std::string fileName_;
  GCodeProgram program_;
  int line_ = 0;
  bool ended_ = false;
  int motion_ = -1;
  int planeAxis_ = 2;
  bool inches_ = false;
  bool incremental_ = false;
  double feed_mmpm_ = 0.0;
  double spindleSpeed_rpm_ = 0.0;
  SpindleState spindle_ = SpindleState::Off;
  int pendingTool_ = 0;
  int tool_ = 0;
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotary_deg_ = Eigen::Vector3d::Zero();
};

}  // namespace

GCodeProgram GCodeReader::read(std::string_view text, const std::string& fileName) {
  Interpreter interpreter(fileName);
  int lineNumber = 0;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    interpreter.readLine(text.substr(begin, end - begin), ++lineNumber);
    begin = end + 1;
  }
  return std::move(interpreter.program());
}

GCodeProgram GCodeReader::readFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    GCodeProgram program;
    program.errors.push_back(path + ": error: cannot open G-code file");
    return program;
  }
  std::ostringstream contents;
  contents << file.rdbuf();
  return read(contents.str(), path);
}

}  // namespace vmt::machining
