#include "optim/grid_search.hpp"

namespace tmdopt::optim {

const OptionTable<GridOptions>& grid_option_table() {
  static const OptionTable<GridOptions> table(
      "grid",
      {{"points", &GridOptions::points,
        "grid points per variable, endpoints included: one integer >= 2 for all variables or one per "
        "variable",
        kMaxCountOption},
       {"batch", &GridOptions::batch, "points per block (one block = one batch for the harness), >= 1"},
       {"max_points", &GridOptions::max_points, "refuse grids with more points than this, >= 1",
        kUnlimitedCount}});
  return table;
}

GridSearch::GridSearch(GridOptions options)
    : LatticeSearch("grid", grid_option_table(), std::move(options), LatticeCoverage::kFull) {}

RegistryEntry<Optimizer> grid_entry() {
  return {"grid",
          "ergodic search: every point of a full-factorial grid of the box (Liu, Li & Yu 2019, sec. 6.2)",
          grid_option_table().describe(), [](const nlohmann::json& params) -> std::unique_ptr<Optimizer> {
            GridOptions options;
            grid_option_table().apply(params, options);
            return std::make_unique<GridSearch>(std::move(options));
          }};
}

}  // namespace tmdopt::optim
