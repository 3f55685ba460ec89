#include "cli/method_list.h"

#include <algorithm>

#include "common/message_text.h"
#include "pipeline/compare.h"
#include "plan/method_info.h"

namespace trajlab::cli {

std::vector<Method> methodList(const Args& args) {
  if (!args.has("--methods")) return everyMethod();
  // Comma-separated ids; an empty one (",," or a trailing comma) is a usage error, not skipped.
  const std::string list = args.value("--methods");
  std::vector<Method> methods;
  size_t start = 0;
  while (true) {
    const size_t comma = list.find(',', start);
    const std::string id = list.substr(start, comma == std::string::npos ? comma : comma - start);
    if (id.empty())
      throw UsageError("--methods '" + printable(list) + "': empty method id (ids: --help)");
    const Method method = methodFromId(id);
    if (std::find(methods.begin(), methods.end(), method) != methods.end())
      throw UsageError("--methods '" + printable(list) + "': " + printable(id) +
                       " is listed twice");
    methods.push_back(method);
    if (comma == std::string::npos) return methods;
    start = comma + 1;
  }
}

}  // namespace trajlab::cli
