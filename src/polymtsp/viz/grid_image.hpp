#pragma once
// Picture of a map_server grid with its polygon on top (import-grid --png).
#include <string>

#include "polymtsp/grid/grid_map.hpp"
#include "polymtsp/viz/render.hpp"

struct _cairo_surface;

namespace polymtsp::viz {

/// The grid as a cairo image (one pixel per cell, row 0 at the top) in greys: free white,
/// unknown light grey, occupied dark grey, whatever the import kept. The caller destroys it.
::_cairo_surface* grid_grey_surface(const grid::OccupancyGrid& g);

/// The scale bar of render_grid_picture: a round length in metres (at most a quarter of the
/// grid's width) and its length in the picture (pixels).
ScaleBar grid_scale_bar(const grid::OccupancyGrid& g, int width_px = 1000);

/// PNG bytes: the grid's pixels (free of the polygon's component white, other free pixels pale
/// blue, removed specks pale red, unknown grey, occupied black), scaled to about width_px wide
/// (100..8000; nearest-neighbour, image row 0 at the top), with the polygon's border and holes
/// drawn over it in red, and a scale bar in metres in the lower-left corner. Throws InputError when cairo fails.
std::string render_grid_picture(const grid::GridMap& m, int width_px = 1000);

}  // namespace polymtsp::viz
