#include "metrics/paper_table2.h"

namespace trajlab {

std::optional<PaperRow> paperTable2(Method method) {
  return methodInfo(method).paperTable2;
}

}  // namespace trajlab
