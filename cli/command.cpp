#include "cli/command.hpp"

#include <algorithm>

namespace gnp::cli {

namespace {
std::vector<command>& storage() {
  static std::vector<command> all;
  return all;
}
}  // namespace

void add_command(command c) {
  auto& all = storage();
  all.push_back(std::move(c));
  std::stable_sort(all.begin(), all.end(),
                   [](const command& a, const command& b) { return a.order < b.order; });
}

const std::vector<command>& commands() {
  return storage();
}

}  // namespace gnp::cli
