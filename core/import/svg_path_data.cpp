#include "import/svg_path_data.h"

#include <cctype>
#include <string>

#include "common/error.h"
#include "common/message_text.h"
#include "import/svg_numbers.h"

namespace trajlab {
namespace {

using Kind = PathCommand::Kind;

// The number of numbers each command takes.
int argumentCount(char upper) {
  switch (upper) {
    case 'M':
    case 'L':
    case 'T':
      return 2;
    case 'H':
    case 'V':
      return 1;
    case 'C':
      return 6;
    case 'S':
    case 'Q':
      return 4;
    case 'A':
      return 7;
    default:
      return 0;  // Z
  }
}

}  // namespace

std::vector<PathCommand> parsePathData(std::string_view d, std::size_t maxCommands) {
  std::vector<PathCommand> commands;
  SvgNumbers in(d);
  Vec2 current = Vec2::Zero(), subpathStart = Vec2::Zero();
  // The control point S and T reflect, when the command before was of their kind.
  Vec2 lastCubic = Vec2::Zero(), lastQuadratic = Vec2::Zero();
  char previous = 0;  // the command before, upper case
  char command = 0;   // the command in force (repeated implicitly), as written
  while (!in.atEnd()) {
    if (in.numberNext()) {
      // An implicit repetition: of the command before (after M, of L; after Z, none).
      if (command == 0 || std::toupper(command) == 'Z')
        throw Error("a number at character " + std::to_string(in.position()) +
                    " follows no command that takes one");
      if (command == 'M') command = 'L';
      if (command == 'm') command = 'l';
    } else {
      const std::size_t at = in.position();
      const char c = in.take();
      if (argumentCount(static_cast<char>(std::toupper(c))) == 0 && std::toupper(c) != 'Z')
        throw Error("unknown command '" + printable(std::string(1, c)) + "' at character " +
                    std::to_string(at));
      if (command == 0 && std::toupper(c) != 'M')
        throw Error("it must begin with M or m, not '" + std::string(1, c) + "'");
      command = c;
    }
    if (commands.size() >= maxCommands)
      throw Error("it holds more than " + std::to_string(maxCommands) + " commands");
    const char upper = static_cast<char>(std::toupper(command));
    const bool relative = command != upper;
    const Vec2 base = relative ? current : Vec2(0, 0);
    const auto point = [&]() -> Vec2 {
      const double x = in.number();
      return Vec2(x, in.number()) + base;
    };
    PathCommand out;
    switch (upper) {
      case 'M':
        out.kind = Kind::Move;
        out.end = point();
        subpathStart = out.end;
        break;
      case 'L':
      case 'H':
      case 'V':
        out.kind = Kind::Line;
        if (upper == 'L') {
          out.end = point();
        } else {
          const double v = in.number();
          out.end = current;
          out.end[upper == 'H' ? 0 : 1] = v + (relative ? current[upper == 'H' ? 0 : 1] : 0);
        }
        break;
      case 'C':
      case 'S':
        out.kind = Kind::Cubic;
        out.c1 = upper == 'C'                         ? point()
                 : previous == 'C' || previous == 'S' ? Vec2(2 * current - lastCubic)
                                                      : current;
        out.c2 = point();
        out.end = point();
        lastCubic = out.c2;
        break;
      case 'Q':
      case 'T':
        out.kind = Kind::Quadratic;
        out.c1 = upper == 'Q'                         ? point()
                 : previous == 'Q' || previous == 'T' ? Vec2(2 * current - lastQuadratic)
                                                      : current;
        out.end = point();
        lastQuadratic = out.c1;
        break;
      case 'A':
        out.kind = Kind::Arc;
        out.rx = in.number();
        out.ry = in.number();
        out.rotationDeg = in.number();
        out.largeArc = in.flag();
        out.sweep = in.flag();
        out.end = point();
        break;
      default:  // Z
        out.kind = Kind::Close;
        out.end = subpathStart;
        break;
    }
    current = out.end;
    previous = upper;
    commands.push_back(out);
  }
  return commands;
}

}  // namespace trajlab
