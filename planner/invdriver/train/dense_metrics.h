// The shared trunk's validation metrics: IoU of each BEV raster (a cell predicted where its
// sigmoid reaches 0.5) and the depth head's absolute relative error (expected depth against the
// renderer's, over cells that see a surface nearer than depth_max), accumulated as counts.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "planner/invdriver/model/model.h"
#include "planner/invdriver/train/losses.h"

namespace invd {

// A batch's counts: "inter/NAME" and "union/NAME" per known raster (planner/bev_raster.h
// names), "depth_abs_rel_sum" and "depth_cells". Add them over batches.
std::map<std::string, double> denseCounts(const ModelOutput& out,
                                          const std::vector<SampleTargets>& targets,
                                          const InvDriverConfig& config);
void addCounts(const std::map<std::string, double>& batch, std::map<std::string, double>* total);
// "iou_NAME" per raster with a union, "depth_abs_rel" where cells were counted.
std::map<std::string, double> denseMetrics(const std::map<std::string, double>& counts);

}  // namespace invd
