// Oriented-box geometry shared by the collision monitor and the time-to-collision projection:
// the FCL box-box test behind a bounding-circle broad phase, and nuPlan's "agent behind" rule.
#pragma once

#include "sim/world/types.h"

namespace invd {

// Height given to both boxes of an FCL test; both stand on z = 0, so the test is 2-D.
constexpr double kCollisionBoxHeight = 2.0;

// Radius of the circle around the box centre that holds the whole box.
double halfDiagonal(const Box2& b);

// Exact oriented-box overlap on the ground plane: FCL (fcl::Boxd, fcl::collide).
bool boxesOverlapFcl(const Box2& a, const Box2& b);

// The test every caller uses: centre distance against the sum of half diagonals, then FCL.
bool boxesOverlap(const Box2& a, const Box2& b);

// Whether the segment p0-p1 meets the (closed) box.
bool segmentIntersectsBox(const Vec2& p0, const Vec2& p1, const Box2& b);

// nuPlan's is_agent_behind: the direction from the rear axle to p is more than
// angle_tolerance_deg away from the ego heading (150 degrees: a 60-degree cone behind).
bool isBehind(const Pose2& rear_axle, const Vec2& p, double angle_tolerance_deg = 150.0);

// An agent's ground velocity: its velocity vector, or speed along its heading when the vector
// was left at zero.
Vec2 agentVelocity(const Agent& a);

}  // namespace invd
