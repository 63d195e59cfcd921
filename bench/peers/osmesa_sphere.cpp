// The peer of raster_bench's sphere case: Mesa's llvmpipe (OSMesa, off-screen, CPU) drawing the
// same 1,000,000-triangle uv sphere (1000 segments x 501 rings, the same vertices, normals and
// triangles as radiant::make_uv_sphere) at 1920x1080 with fixed-function Gouraud lighting (one
// point light, one directional light, diffuse + specular material), no anti-aliasing: per frame
// glClear, glDrawElements, glFinish. Threads: Mesa's LP_NUM_THREADS. Prints one line per frame
// and the median, after warm-up frames that are not counted.
//   LP_NUM_THREADS=2 osmesa_sphere [FRAMES] [WARMUP]
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 10, warmup = argc > 2 ? std::atoi(argv[2]) : 2;
  const int width = 1920, height = 1080, segments = 1000, rings = 501;
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx) {
    std::fprintf(stderr, "osmesa_sphere: OSMesaCreateContextExt failed\n");
    return 1;
  }
  std::vector<unsigned char> buffer(std::size_t(width) * height * 4);
  if (!OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    std::fprintf(stderr, "osmesa_sphere: OSMesaMakeCurrent failed\n");
    return 1;
  }
  // The sphere, as make_uv_sphere builds it (row i from the north pole, column j around y).
  std::vector<float> positions, normals;
  const float pi = 3.14159265358979f;
  for (int i = 0; i <= rings; ++i) {
    const float theta = pi * float(i) / float(rings);
    const float st = (i == 0 || i == rings) ? 0 : std::sin(theta), ct = i == 0 ? 1 : (i == rings ? -1 : std::cos(theta));
    for (int j = 0; j <= segments; ++j) {
      const float phi = 2 * pi * float(j) / float(segments);
      const float d[3] = {st * std::cos(phi), ct, -st * std::sin(phi)};
      positions.insert(positions.end(), d, d + 3);
      normals.insert(normals.end(), d, d + 3);
    }
  }
  std::vector<unsigned> indices;
  const unsigned columns = unsigned(segments + 1);
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const unsigned a = unsigned(i) * columns + unsigned(j), b = unsigned(i + 1) * columns + unsigned(j);
      const unsigned c = b + 1, d = a + 1;
      if (i != rings - 1) indices.insert(indices.end(), {a, b, c});
      if (i != 0) indices.insert(indices.end(), {a, c, d});
    }
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  const double fovy = 40 * 3.14159265358979 / 180, aspect = double(width) / height, near = 0.1, far = 100;
  const double top = near * std::tan(fovy / 2);
  glFrustum(-top * aspect, top * aspect, -top, top, near, far);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -3.2f);  // the camera at (0, 0, 3.2) looking at the origin
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  const float point[] = {2, 3, 4, 1}, white[] = {1, 1, 1, 1}, sun[] = {-1, 1, 0.5f, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, point);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 1.0f / 29);  // 1/r^2, 1 at the light's distance
  glLightfv(GL_LIGHT1, GL_POSITION, sun);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, white);
  const float kd[] = {0.5f, 0.5f, 0.5f, 1}, ks[] = {0.3f, 0.3f, 0.3f, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, kd);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, ks);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, positions.data());
  glNormalPointer(GL_FLOAT, 0, normals.data());
  std::vector<double> ms;
  for (int f = 0; f < warmup + frames; ++f) {
    const auto t0 = std::chrono::steady_clock::now();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), GL_UNSIGNED_INT, indices.data());
    glFinish();
    const double t = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (f >= warmup) {
      ms.push_back(t);
      std::printf("frame %d %.2f ms\n", f - warmup, t);
    }
  }
  std::sort(ms.begin(), ms.end());
  std::printf("osmesa median %.2f ms over %d frames (%zu triangles, %dx%d)\n", ms[ms.size() / 2], frames,
              indices.size() / 3, width, height);
  // A checksum of the image, so that the work cannot be skipped and a black frame shows.
  unsigned long long sum = 0;
  for (std::size_t k = 0; k < buffer.size(); k += 4) sum += buffer[k] + buffer[k + 1] + buffer[k + 2];
  std::printf("osmesa image sum %llu\n", sum);
  OSMesaDestroyContext(ctx);
  return 0;
}
