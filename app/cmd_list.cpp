// tmdopt list — problems and optimisers with their options and defaults.
#include <iostream>

#include "app/commands.hpp"
#include "optim/registry.hpp"
#include "problems/builtin_problems.hpp"

namespace tmdopt::app {

namespace {
template <class T>
void print_entries(const char* title, const optim::Registry<T>& registry) {
  std::cout << title << ":\n";
  for (const auto& e : registry.entries()) {
    std::cout << "  " << e.name << " — " << e.summary << "\n";
    for (const auto& o : e.options)
      std::cout << "      " << o.key << " (" << o.type << ", default " << o.default_value.dump()
                << (o.max && *o.max < optim::kUnlimitedCount
                        ? ", at most " + optim::detail::format_limit(*o.max)
                        : "")
                << "): " << o.doc << "\n";
  }
}
}  // namespace

void add_list_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("list", "List problems and optimisers with their options and defaults");
  cmd->callback([] {
    print_entries("problems", problems::problem_registry());
    print_entries("optimizers", optim::optimizer_registry());
  });
}

}  // namespace tmdopt::app
