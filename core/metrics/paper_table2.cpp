#include "metrics/paper_table2.h"
#include "plan/method_info.h"

namespace trajlab {

std::optional<PaperRow> paperTable2(Method method) {
  return methodInfo(method).paperTable2;
}

}  // namespace trajlab
