// GCodeReader: the RS-274 subset used in 3-axis milling, read into a Toolpath.
//
// Supported: G0 G1 G2 G3 (arcs by I/J/K centre offsets, always incremental, or by R, negative R for
// more than 180 degrees; full circles with I/J/K; helical arcs), G17 G18 G19 planes, G20/G21
// units, G90/G91 distance modes, G94 feed per minute, G54 (identity work offset), G40/G49/G80
// (cancel modes that are already cancelled: accepted), F, S with M3/M4/M5, T with M6, M7/M8/M9
// (coolant: no effect on the forces), N words, comments in parentheses or after ';', '%' lines,
// M2/M30 (end: later lines are ignored), G4 P<seconds> (dwell, without axis words; a Dwell move),
// rotary axes A B C in degrees with G0/G1 (not with arcs; F in degrees/min when only they move). Everything else, and every malformed line, gives a
// diagnostic `file:line: error: message` (clang style); reading goes on to report all of them.
// Within a block: plane, units and distance mode first (so "G20 F10" is 10 inch/min), then F, S,
// T, M6, M3/M4/M5, then the motion, then M2/M30.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "machining/Toolpath.h"

namespace vmt::machining {

struct GCodeProgram {
  Toolpath toolpath;
  std::vector<std::string> errors;  ///< "file:line: error: message"
  bool ok() const { return errors.empty(); }
};

class GCodeReader {
 public:
  /// Reads program text; `fileName` only labels the diagnostics.
  static GCodeProgram read(std::string_view text, const std::string& fileName);
  /// Reads a file; a file that cannot be opened gives one diagnostic.
  static GCodeProgram readFile(const std::string& path);
};

}  // namespace vmt::machining
