# Results files, report.md and the HTML pages with their SVG charts and BEV thumbnails.
invd_library(invd_report
  SOURCES results.cpp run_trace.cpp svg_plot.cpp html_common.cpp run_page.cpp compare_page.cpp
          ablate_page.cpp
  DEPS invd_metrics invd_render invd_world nlohmann_json::nlohmann_json)
