# The shared camera trunk (issue "camera perception"): backbone, a depth head on the stride-8
# level, the lift weighted by the predicted depth of each pillar point, and dense BEV heads
# (rasters, centre heatmap, boxes), trained alone (trunk_only) on the renderer's depth and the
# rasters drawn from the labels. The camera InVDriver and the Table 2 rows build on its weights.
profile: cpu
depth_bins: 40        # 1 m bins over [1, 41] m; the last also holds farther surfaces and the sky
depth_min: 1.0
depth_max: 41.0
depth_lift: true
bev_heads: true
trunk_only: true
loss:
  depth: 1.0
  bev_raster: 1.0
  bev_centre: 1.0
  bev_box: 0.25
