#include "planner/invdriver/eval/open_loop_report.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "planner/bev_raster.h"

namespace invd {
namespace fs = std::filesystem;
using nlohmann::json;

const std::vector<std::string>& openLoopFigureNames() {
  static const std::vector<std::string> names = {"l2_1s",           "l2_2s",
                                                 "l2_3s",           "l2_avg",
                                                 "col_1s",          "col_2s",
                                                 "col_3s",          "col_avg",
                                                 "map_ap_divider",  "map_ap_ped_crossing",
                                                 "map_ap_boundary", "map_map",
                                                 "det_ap",          "det_ap_agnostic",
                                                 "min_ade",         "min_fde",
                                                 "miss_rate",       "smooth_map",
                                                 "smooth_plan",     "map_chamfer",
                                                 "plan_jerk",       "plan_oscillation",
                                                 "motion_jerk",     "motion_oscillation"};
  return names;
}

std::string openLoopMarkdown(const OpenLoopRows& rows) {
  std::ostringstream s;
  s << "| planner |";
  for (const auto& n : openLoopFigureNames()) s << " " << n << " |";
  s << "\n|---|";
  for (size_t i = 0; i < openLoopFigureNames().size(); ++i) s << "---:|";
  s << "\n";
  auto cell = [](const json& v, const char* fmt) {
    if (!v.is_number()) return std::string("–");
    char buf[32];
    std::snprintf(buf, sizeof buf, fmt, v.get<double>());
    return std::string(buf);
  };
  for (const auto& [name, r] : rows) {
    s << "| " << name << " |";
    for (const auto& n : openLoopFigureNames()) {
      const json v = r.value(n, json(nullptr));
      std::string c = cell(v, n.rfind("col_", 0) == 0 ? "%.4f" : "%.3f");
      if (r.contains(n + "_gt")) {
        const json g = r.value(n + "_gt", json(nullptr));
        if (v.is_number() && g.is_number()) c += " (GT " + cell(g, "%.3f") + ")";
      }
      s << " " << c << " |";
    }
    s << "\n";
  }
  return s.str();
}

std::string denseMarkdown(const json& d) {
  std::ostringstream s;
  s << "## Dense BEV heads\n\nIoU of each raster (a cell predicted where its sigmoid reaches "
       "0.5), the depth head's absolute relative error and the centre heatmap's peaks as "
       "class-agnostic detections (nuScenes AP over 0.5, 1, 2 and 4 m), on "
    << d.value("samples", 0) << " samples.\n\n|";
  std::vector<std::string> keys;
  for (const char* n : kBevRasterNames) keys.push_back(std::string("iou_") + n);
  keys.push_back("depth_abs_rel");
  keys.push_back("heatmap_det_ap_agnostic");
  for (const auto& k : keys) s << " " << k << " |";
  s << "\n|";
  for (size_t i = 0; i < keys.size(); ++i) s << "---:|";
  s << "\n|";
  for (const auto& k : keys) {
    const json v = d.value(k, json(nullptr));
    char buf[32] = "–";
    if (v.is_number()) std::snprintf(buf, sizeof buf, "%.3f", v.get<double>());
    s << " " << buf << " |";
  }
  s << "\n";
  return s.str();
}

namespace {

// The lead-vehicle table (LeadDetection), a row per source of agents; empty without rows.
std::string leadDetectionMarkdown(const json& lead) {
  std::ostringstream md;
  bool header = false;
  for (const char* source : {"invdriver", "heatmap"}) {
    if (!lead.is_object() || !lead.contains(source) || lead[source].is_null()) continue;
    const json& r = lead[source];
    if (!header) {
      md << "\n## Is the lead vehicle seen?\n\nSamples with a lead vehicle in the ego's lane, by "
            "its distance ahead: the share with a predicted agent (score >= "
         << r["score_threshold"].get<double>() << ") within " << r["match_distance_m"].get<double>()
         << " m of its centre (samples); the median longitudinal error of the prediction in the "
            "lane nearest to it; the median speed error of the matched prediction (both predicted "
            "minus true).\n\n| agents |";
      for (const json& b : r["bins"])
        md << " " << b["from_m"].get<double>() << "-" << b["to_m"].get<double>() << " m |";
      md << "\n|---|";
      for (size_t k = 0; k < r["bins"].size(); ++k) md << "---:|";
      md << "\n";
      header = true;
    }
    md << "| " << source << " |";
    for (const json& b : r["bins"]) {
      char cell[128];
      auto fig = [&](const char* key, const char* fmt) {
        char f[32] = "–";
        if (b[key].is_number()) std::snprintf(f, sizeof f, fmt, b[key].get<double>());
        return std::string(f);
      };
      if (b["found"].is_null())
        std::snprintf(cell, sizeof cell, " – (0) |");
      else
        std::snprintf(cell, sizeof cell, " %.2f (%d), %s, %s |", b["found"].get<double>(),
                      b["samples"].get<int>(), fig("x_error_m_median", "%+.1f m").c_str(),
                      fig("speed_error_m_s_median", "%+.1f m/s").c_str());
      md << cell;
    }
    md << "\n";
  }
  return md.str();
}

}  // namespace

void writeOpenLoopReport(const OpenLoopReport& r, const std::string& dir) {
  json j;
  j["split"] = r.split;
  j["samples"] = r.samples;
  j["weights"] = r.weights;
  j["ego_mlp_weights"] = r.ego_mlp_weights;
  j["planners"] = json::object();
  for (const auto& [n, row] : r.planners) j["planners"][n] = row;
  j["by_command"] = json::object();
  for (const auto& [n, row] : r.by_command) j["by_command"][n] = row;
  j["by_situation"] = json::object();
  for (const auto& [n, row] : r.by_situation) j["by_situation"][n] = row;
  if (r.invdriver && r.samples > 0)
    j["invdriver_ms_per_sample"] = 1000 * r.model_seconds / double(r.samples);
  if (r.invdriver) j["invdriver_image_swap"] = r.image_swap;
  if (r.invdriver) j["invdriver_agent_removal"] = r.agent_removal;
  if (r.invdriver) j["lead_detection"] = r.lead_detection;
  if (!r.dense.is_null()) j["dense"] = r.dense;
  j["seconds"] = r.seconds;
  std::ofstream(fs::path(dir) / "open_loop.json") << j.dump(2) << "\n";
  if (!r.per_sample.is_null())
    std::ofstream(fs::path(dir) / "open_loop_samples.json") << r.per_sample.dump() << "\n";
  std::ofstream md(fs::path(dir) / "open_loop.md");
  md << "# Open-loop evaluation\n\n"
     << "Split `" << r.split << "`, " << r.samples << " samples"
     << (r.weights.empty() ? "" : ", InVDriver `" + r.weights + "`") << ".\n\n"
     << openLoopMarkdown(r.planners) << "\n"
     << "L2 in m and collision rate as a fraction (mean over the steps up to t, VAD/ST-P3 style; "
        "samples with a full expert future); APs in [0, 1]; minADE/minFDE in m; smoothness: "
        "mean |heading change| per segment in rad (ground truth in brackets); – where a planner "
        "has no such output.\n\n"
     << "## By navigation command\n\n"
     << openLoopMarkdown(r.by_command) << "\n"
     << "## With a lead vehicle (0-30 m ahead on the ego's lane)\n\n"
     << "The expert slows: its 3 s path is at least 3 m shorter than the current speed's.\n\n"
     << openLoopMarkdown(r.by_situation) << "\n";
  if (!r.dense.is_null()) md << denseMarkdown(r.dense);
  if (r.invdriver) md << leadDetectionMarkdown(r.lead_detection);
  if (r.invdriver && !r.agent_removal.is_null()) {
    const json& ar = r.agent_removal;
    char line[320];
    std::snprintf(line, sizeof line,
                  "\nScene dependence: on %d samples with a lead vehicle in the ego's lane "
                  "(median %.1f m ahead), removing it from the input moves InVDriver's planned "
                  "points %.2f m (median; mean %.2f m) and makes the plan %.2f m longer "
                  "(median).\n",
                  ar["samples"].get<int>(), ar["lead_distance_m_median"].get<double>(),
                  ar["moved_m_median"].get<double>(), ar["moved_m_mean"].get<double>(),
                  ar["longer_m_median"].get<double>());
    md << line;
  }
  if (r.invdriver && !r.image_swap.is_null()) {
    const json& sw = r.image_swap;
    char line[320];
    std::snprintf(line, sizeof line,
                  "\nImage dependence: given the next sample's images (own ego status and "
                  "command), InVDriver's planned points move %.3f m (%.2f of their move when "
                  "the whole input is the next sample's), map points %.3f m, agent centres "
                  "%.3f m.\n",
                  sw["plan_m"].get<double>(), sw["plan_share"].get<double>(),
                  sw["map_m"].get<double>(), sw["agent_m"].get<double>());
    md << line;
    if (sw.value("braking_lead_plan_m_median", json()).is_number()) {
      std::snprintf(line, sizeof line,
                    "On the %d samples whose expert slows for a lead vehicle the planned points "
                    "move %.3f m (median).\n",
                    sw["braking_lead_samples"].get<int>(),
                    sw["braking_lead_plan_m_median"].get<double>());
      md << line;
    }
    if (sw.value("correction_m", json()).is_number()) {
      std::snprintf(line, sizeof line,
                    "The decoder's correction moves the planned points %.4f m from the plan "
                    "prior's on average.\n",
                    sw["correction_m"].get<double>());
      md << line;
    }
  }
}

}  // namespace invd
