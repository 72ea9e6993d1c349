// Cells of space (Zhou 5.3-5.5): the sides of patches that face each other across the wedges
// of radially sorted non-manifold edges bound the same cell. In each connected component the
// one cell of negative signed volume is unbounded; winding numbers spread from it (0) across
// patches by their jumps; a component nested in another gets the winding numbers of the cell
// of the other that holds it (found by an exact ray).
#pragma once

#include "engine/arrangement/arrangement.hpp"
#include "engine/arrangement/edge_fans.hpp"

namespace csgeval::arrangement {

// Fills arr.cells, arr.component_count and every patch's component and cells.
void build_cells(Arrangement& arr, const EdgeFans& fans);

}  // namespace csgeval::arrangement
