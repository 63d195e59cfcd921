#include "radiant/light/area_light.h"

namespace radiant {

PointLight AreaLight::as_point_light() const {
  return {centroid, radiance * area, mean_normal, two_sided};
}

void AreaLight::measure(const TriangleMesh& m) {
  double a = 0;
  Vec3 c(0, 0, 0), n(0, 0, 0);
  for (std::size_t f = 0; f < m.triangle_count(); ++f) {
    const Vec3 fn = m.face_normal(f);
    const float fa = 0.5f * length(fn);
    a += fa;
    c += (m.vertex(f, 0) + m.vertex(f, 1) + m.vertex(f, 2)) * (fa / 3);
    n += fn * 0.5f;
  }
  area = static_cast<float>(a);
  centroid = area > 0 ? c / area : Vec3();
  mean_normal = length_squared(n) > 0 ? normalize(n) : Vec3(0, 0, 1);
}

}  // namespace radiant
