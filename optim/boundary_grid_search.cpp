#include "optim/boundary_grid_search.hpp"

namespace tmdopt::optim {

const OptionTable<GridOptions>& boundary_grid_option_table() {
  static const OptionTable<GridOptions> table(
      "boundary_grid",
      {{"points", &GridOptions::points,
        "grid points per variable, endpoints included: one integer >= 2 for all variables or one per "
        "variable",
        kMaxCountOption},
       {"batch", &GridOptions::batch, "points per block (one block = one batch for the harness), >= 1"},
       {"max_points", &GridOptions::max_points, "refuse grids with more boundary points than this, >= 1",
        kUnlimitedCount}});
  return table;
}

BoundaryGridSearch::BoundaryGridSearch(GridOptions options)
    : LatticeSearch("boundary_grid", boundary_grid_option_table(), std::move(options),
                    LatticeCoverage::kBoundary) {}

RegistryEntry<Optimizer> boundary_grid_entry() {
  return {"boundary_grid",
          "\"integer programming\": only the grid points on the box's boundary faces (Liu, Li & Yu 2019, "
          "sec. 6.3)",
          boundary_grid_option_table().describe(),
          [](const nlohmann::json& params) -> std::unique_ptr<Optimizer> {
            GridOptions options;
            boundary_grid_option_table().apply(params, options);
            return std::make_unique<BoundaryGridSearch>(std::move(options));
          }};
}

}  // namespace tmdopt::optim
