#pragma once
// The guard in front of dxflib: an ASCII DXF's group structure checked before dxflib reads it, so
// that what dxflib would misread or choke on is refused with the line it is on. dxflib reads
// numbers that are not numbers as 0, loops for ever on a line longer than its buffer, allocates
// what a vertex count says, and names no line; this check makes each of those an Error.

#include <string>
#include <string_view>
#include <vector>

namespace trajlab {

// An entity TrajLab draws (LINE, ARC, CIRCLE, LWPOLYLINE, POLYLINE) in the ENTITIES section.
struct DxfEntityMark {
  std::string kind;
  int line = 0;        // the line of its name
  std::string handle;  // group 5, or "" when the file gives none
  int index = 0;       // its place among all the section's entities, from 1

  // "LINE (handle 2F, line 12)", or "ARC (entity 3, line 40)" without a handle.
  std::string name() const;
};

// Checks `text` (the file `file`, for messages) and returns its drawn entities in file order.
// Throws Error "FILE: line N: …" for a binary DXF (a NUL byte), a line longer than dxflib's
// buffer, a group code that is no integer from 0 to 1071, a value missing at the end, no final
// 0/EOF (a truncated file), more than limits::kMaxPathPoints entities, a drawn entity's number
// that is not finite or integer that is not an integer, a vertex or point count (LWPOLYLINE 90,
// SPLINE 72–74, LEADER 76) beyond limits::kMaxPathPoints, and an LWPOLYLINE whose vertices are
// not as many as its group 90 says.
std::vector<DxfEntityMark> checkDxfGroups(std::string_view text, const std::string& file);

// dxflib's line buffer: the longest line it reads, line end included [characters].
constexpr std::size_t kDxfMaxLineLength = 1022;

}  // namespace trajlab
