// Frame conversions: SUMO navigational angles <-> yaw, world <-> ego frame, ego box from pose.
#pragma once

#include "sim/world/types.h"

namespace invd {

constexpr double kPi = 3.14159265358979323846;

// SUMO angle: degrees, 0 = north, clockwise. Yaw: radians, 0 = east, counter-clockwise.
double sumoAngleToYaw(double angle_deg);
double yawToSumoAngle(double yaw);
double wrapAngle(double a);  // to (-pi, pi]

Vec2 worldToEgo(const Pose2& ego, const Vec2& p);
Vec2 egoToWorld(const Pose2& ego, const Vec2& p);
Pose2 worldToEgo(const Pose2& ego, const Pose2& p);

// The ego's oriented box for a rear-axle pose.
Box2 egoBox(const Pose2& rear_axle, const EgoGeometry& g);

}  // namespace invd
