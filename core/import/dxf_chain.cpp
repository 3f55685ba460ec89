#include "import/dxf_chain.h"

namespace trajlab {

SubPath reversed(const SubPath& path) {
  SubPath back;
  back.where = path.where;
  back.start = path.pieces.empty() ? path.start : path.pieces.back().end;
  for (std::size_t i = path.pieces.size(); i-- > 0;) {
    PathPiece piece = path.pieces[i];
    piece.end = i == 0 ? path.start : path.pieces[i - 1].end;
    piece.ccw = !piece.ccw;
    back.pieces.push_back(piece);
  }
  return back;
}

std::vector<SubPath> chainParts(std::vector<SubPath> parts, double tolerance) {
  std::vector<SubPath> chains;
  std::vector<int> partCounts;  // parts in each chain
  const auto end = [](const SubPath& p) {
    return p.pieces.empty() ? p.start : p.pieces.back().end;
  };
  const auto meets = [&](const Vec2& a, const Vec2& b) { return (a - b).norm() <= tolerance; };
  for (SubPath& part : parts) {
    if (!chains.empty()) {
      SubPath& chain = chains.back();
      // A lone part may be turned round to meet this one.
      if (partCounts.back() == 1 && !meets(end(chain), part.start) &&
          !meets(end(chain), end(part)) &&
          (meets(chain.start, part.start) || meets(chain.start, end(part))))
        chain = reversed(chain);
      if (meets(end(chain), end(part)) && !meets(end(chain), part.start)) part = reversed(part);
      if (meets(end(chain), part.start)) {
        chain.pieces.insert(chain.pieces.end(), part.pieces.begin(), part.pieces.end());
        ++partCounts.back();
        continue;
      }
    }
    chains.push_back(std::move(part));
    partCounts.push_back(1);
  }
  return chains;
}

}  // namespace trajlab
