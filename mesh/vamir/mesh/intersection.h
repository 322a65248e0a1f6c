#pragma once
// Intersection predicates the active interface uses to reject moves that would make its faces
// cross (section 5 says nothing about it; a blocky seed evolving freely would fold). Plain double
// arithmetic, no exact predicates: the tests guard against folds, not against touching at the
// last bit.
#include <array>

#include "vamir/vec.h"

namespace vamir::mesh {

/// 3D: true when segment (p0, p1) meets triangle t. Cases: endpoints strictly on one side -> no;
/// both in t's plane -> no (coplanar contact is left to the orientation checks); one endpoint in
/// the plane -> whether it lies in the closed triangle; otherwise whether the crossing point lies
/// in the closed triangle.
bool segment_meets_triangle(const Vec3& p0, const Vec3& p1, const std::array<Vec3, 3>& t);

/// 3D: true when point x lies strictly inside tetrahedron (a, b, c, d) of either orientation.
bool point_in_tetrahedron(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c,
                          const Vec3& d);

/// 2D (z ignored): true when the closed segments (a0, a1) and (b0, b1) meet; collinear segments
/// meet when they overlap.
bool segments_meet_2d(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1);

/// 2D (z ignored): true when x lies strictly inside triangle (a, b, c) of either orientation.
bool point_in_triangle_2d(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c);

/// det(b - a, c - a, d - a): six times the signed volume of tetrahedron (a, b, c, d).
inline double orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return dot(cross(b - a, c - a), d - a);
}

/// cross(b - a, c - a) in the xy-plane: twice the signed area of triangle (a, b, c).
inline double orient2d(const Vec3& a, const Vec3& b, const Vec3& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

}  // namespace vamir::mesh
