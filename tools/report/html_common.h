// Pieces both HTML report pages share: the page frame with its inline style and script
// (sortable, filterable tables and the #selftest mode a browser test reads), figure formatting
// and the scrubbing of absolute paths out of shown text.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "tools/report/svg_plot.h"

namespace invd {

// <!DOCTYPE html> ... <body> with the inline CSS, and </body></html> with the inline script.
std::string htmlPageStart(const std::string& title);
std::string htmlPageEnd();

// A figure as the tables show it: "–" for null, integers as is, booleans yes/no, else 3
// decimals; sortValue is the cell's data-v (empty for unknown, 0/1 for booleans).
std::string htmlFigure(const nlohmann::json& v);
std::string sortValue(const nlohmann::json& v);

// Text with every absolute path (a token starting with '/' that holds another '/') cut to its
// file name, so that a page shows no path of the machine it was made on.
std::string scrubPaths(const std::string& text);

// The CSS colour of an infraction marker (render/path_thumbnail.h draws the same) and the
// legend of all of them.
std::string markerCss(const std::string& type);
std::string markerLabel(const std::string& type);  // "route deviation" for route_deviation
std::string markerLegend();

}  // namespace invd
