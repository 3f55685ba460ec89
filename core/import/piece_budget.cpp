#include "import/piece_budget.h"

#include "common/error.h"
#include "common/limits.h"

namespace trajlab {

void PieceBudget::take(std::size_t count, const std::string& where) {
  const auto most = static_cast<std::size_t>(limits::kMaxPathPoints);
  if (count > most - used_) {
    const std::string max = std::to_string(most);
    throw Error(file_ + ": " + where + ": the drawing needs more than " + max +
                " pieces (lines and arcs, with the lines curves are flattened into); TrajLab "
                "reads at most " +
                max);
  }
  used_ += count;
}

}  // namespace trajlab
