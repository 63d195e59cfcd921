#pragma once
// Mitsuba's <transform name="to_world"> with its steps <translate>, <rotate>, <scale>,
// <matrix> and <lookat>. Like Mitsuba, each step is applied after the ones before it: the
// matrix is M = M_last * ... * M_first, acting on column vectors. Internal to the importer.

#include <optional>

#include "radiant/math/transform.h"
#include "radiant/import/mitsuba/xml.h"

namespace radiant {

// The transform an element describes; fails naming the step if it is malformed, singular or
// not affine.
Transform parse_mitsuba_transform(const MitsubaElement& transform);

// The object's <transform name="to_world"> (marked used), or nullopt.
std::optional<Transform> mitsuba_to_world(const MitsubaElement& object);

// Mitsuba's look-at frame: columns (left, up', forward, origin), with forward towards the
// target, left = normalize(up x forward) and up' = forward x left; a rigid, right-handed
// transform whose +x points to the image's left.
Mat4 mitsuba_look_at(Vec3 origin, Vec3 target, Vec3 up);

}  // namespace radiant
