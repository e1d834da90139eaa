// A map's heat maps (DIR/map.svg): one panel per pose coordinate (its certified worst |error|)
// and, when tensions were asked, two per cable (its lowest and highest certified tension, at A or
// at B). Panels are drawn over the grid's first two axes (one axis: a strip); further axes are
// folded, a cell showing the worst over them. Each has a colour bar with its unit. A cell that is
// not certified is hatched grey, one that failed is dark with a cross: never coloured as a value.
#pragma once

#include <string>
#include <vector>

#include "maps/MapFiles.hpp"

namespace cdpr {

std::string mapSvg(const MapDescription& d, const std::vector<MapRow>& rows);

}  // namespace cdpr
