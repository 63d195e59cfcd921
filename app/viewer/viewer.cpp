#include "viewer/viewer.h"

#include <GLFW/glfw3.h>
#include <tbb/parallel_for.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl2.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "radiant/color/srgb.h"
#include "radiant/geometry/scene_bounds.h"
#include "radiant/image/false_colour.h"
#include "radiant/image/image_io.h"
#include "radiant/image/png_io.h"
#include "radiant/live/orbit.h"
#include "viewer/view_script.h"

namespace radiant::app {
namespace {

constexpr int kPanelWidth = 330;

int g_input_frames = 3;  // frames still to draw after input (the callbacks in run_viewer set it)  // the controls' column, right of the image (never over it)

// The renderers as the controls list them: a mode, and the rasterizer's shading.
struct Choice {
  const char* label;
  live::Mode mode;
  ShadingMode shading;
};
constexpr Choice kChoices[] = {{"raster, flat", live::Mode::kRaster, ShadingMode::kFlat},
                               {"raster, Gouraud", live::Mode::kRaster, ShadingMode::kGouraud},
                               {"raster, Phong", live::Mode::kRaster, ShadingMode::kPhong},
                               {"Whitted ray tracer", live::Mode::kWhitted, ShadingMode::kPhong},
                               {"direct lighting", live::Mode::kDirect, ShadingMode::kPhong},
                               {"path tracer", live::Mode::kPath, ShadingMode::kPhong},
                               {"radiosity (Gouraud)", live::Mode::kRadiosity, ShadingMode::kGouraud},
                               {"AOV: albedo", live::Mode::kAlbedo, ShadingMode::kPhong},
                               {"AOV: shading normal", live::Mode::kNormal, ShadingMode::kPhong},
                               {"AOV: depth", live::Mode::kDepth, ShadingMode::kPhong}};

int choice_of(const live::View& v) {
  for (int i = 0; i < int(std::size(kChoices)); ++i)
    if (kChoices[i].mode == v.mode && (v.mode != live::Mode::kRaster || kChoices[i].shading == v.shading)) return i;
  return 2;
}

// The film as the PNG writer would encode it: exposure, tone curve, sRGB bytes.
// In parallel, as write_image does it: exposure, a non-finite channel 0, the curve, the byte.
std::vector<std::uint8_t> display_bytes(const Film& film, float exposure, ToneCurve curve) {
  std::vector<std::uint8_t> bytes(film.pixels().size() * 3);
  const float scale = exposure_scale(exposure);
  tbb::parallel_for(0, film.height(), [&](int y) {
    for (int x = 0; x < film.width(); ++x) {
      const Rgb e = film.at(x, y) * scale;
      const auto finite = [](float v) { return std::isfinite(v) ? v : 0.0f; };
      const Rgb c = tone_map(Rgb(finite(e.r), finite(e.g), finite(e.b)), curve);
      std::uint8_t* b = &bytes[(std::size_t(y) * std::size_t(film.width()) + std::size_t(x)) * 3];
      b[0] = srgb_encode_8bit_fast(c.r), b[1] = srgb_encode_8bit_fast(c.g), b[2] = srgb_encode_8bit_fast(c.b);
    }
  });
  return bytes;
}

// The false-colour luminance view's range: a decade below 0.01 to 10, blue to red.
constexpr float kLuminanceLow = 1e-3f, kLuminanceHigh = 10;

// The window's pixels (controls and all) as a PNG, through the sRGB decoding that the PNG
// writer's encoding undoes.
void screenshot(GLFWwindow* window, const std::string& path) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window, &w, &h);
  std::vector<std::uint8_t> bytes(std::size_t(w) * std::size_t(h) * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, bytes.data());
  Film film(w, h);
  for (int y = 0; y < h; ++y)  // OpenGL's rows run bottom to top
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* b = &bytes[(std::size_t(h - 1 - y) * std::size_t(w) + std::size_t(x)) * 3];
      film.at(x, y) = Rgb(srgb_decode(b[0] / 255.0f), srgb_decode(b[1] / 255.0f), srgb_decode(b[2] / 255.0f));
    }
  write_image(film, path);
}

// Orbit, pan and dolly turn about the look-at point; a scene whose look-at point lies just in
// front of the eye (the Cornell box's: 1 unit of 800) would only look around. Such a point
// moves along the same view to the depth of the scene's centre: the image does not change (a
// thin lens keeps its focus).
Camera with_pivot(Camera c, const Scene& scene) {
  const SceneBounds bounds = bounds_of(scene.meshes);
  const Vec3 forward = c.look_at - c.position;
  const float distance = length(forward);
  if (!(distance > 0) || !(bounds.radius > 0) || distance >= 0.25f * bounds.radius) return c;
  const float depth = std::max(dot(bounds.center - c.position, forward / distance), 0.25f * bounds.radius);
  if (c.focus_distance <= 0) c.focus_distance = distance;
  c.look_at = c.position + forward * (depth / distance);
  return c;
}

struct Session {
  Scene scene;
  Camera home;  // the scene's own camera, for "reset"
  live::View view;
  float exposure = 0;
  ToneCurve curve = ToneCurve::kClamp;
  live::LiveRender engine;
  std::uint64_t requested = 0;
  std::optional<live::Frame> frame;  // what the window shows
  bool reshow = false;               // the display settings changed: upload the frame again

  std::shared_ptr<const Scene> shared;  // what the engine renders; renewed after edits other than the camera's
  bool edited = true;

  // Teaching views: a second renderer right of the wipe, on the same scene and camera; the
  // image as itself, as false-colour luminance, or as its difference to a saved reference.
  bool split = false;
  float wipe = 0.5f;  // the split's place, a fraction of the width
  live::View other_view;
  live::LiveRender other;
  std::uint64_t other_requested = 0;
  std::optional<live::Frame> other_frame;
  enum class Look { kImage, kLuminance, kDifference } look = Look::kImage;
  std::optional<Film> reference;
  std::string reload_error;  // why the changed scene file could not be read; empty: none
  std::optional<std::chrono::steady_clock::time_point> sleep_until;  // a script's sleep

  void submit() {
    if (edited || !shared) shared = std::make_shared<const Scene>(scene), edited = false;
    view.camera = scene.camera;
    requested = engine.request(shared, view);
    if (split) {
      live::View v = other_view;
      v.width = view.width, v.height = view.height, v.threads = view.threads, v.spp = view.spp, v.camera = view.camera;
      v.shadows = view.shadows;
      other_requested = other.request(shared, v);
    }
  }
  bool complete() const {
    const bool mine = !engine.busy() && frame && frame->generation == requested;
    return mine && (!split || (!other.busy() && other_frame && other_frame->generation == other_requested));
  }
  // What the window shows: this renderer's image, the other's right of the wipe.
  Film composed() const {
    Film f = frame->film;
    if (split && other_frame && other_frame->film.width() == f.width() && other_frame->film.height() == f.height()) {
      const int cut = int(wipe * float(f.width()));
      for (int y = 0; y < f.height(); ++y)
        for (int x = cut; x < f.width(); ++x) f.at(x, y) = other_frame->film.at(x, y);
    }
    return f;
  }
};

// One scripted action; false while it must wait.
bool perform(Session& s, const ViewAction& a, GLFWwindow* window, bool& quit) {
  const auto number = [&](std::size_t i) {
    try {
      return std::stof(a.words.at(i));
    } catch (const std::exception&) {
      throw std::invalid_argument(a.verb + ": '" + a.words.at(i) + "' is not a number");
    }
  };
  const auto one_of = [&](std::initializer_list<const char*> words) {
    for (const char* w : words)
      if (a.words.at(0) == w) return;
    std::string list;
    for (const char* w : words) list += std::string(list.empty() ? "" : ", ") + w;
    throw std::invalid_argument(a.verb + ": '" + a.words.at(0) + "' is not one of " + list);
  };
  const std::string& w0 = a.words.empty() ? a.verb : a.words[0];
  // A render that failed fails the script, which would otherwise wait for it for ever.
  if (const auto failed = s.engine.failure(); failed && (a.verb == "wait" || a.verb == "save"))
    throw std::runtime_error("the render failed: " + failed->message);
  if (a.verb == "renderer") one_of({"raster", "whitted", "direct", "path", "radiosity", "albedo", "normal", "depth"});
  if (a.verb == "shading") one_of({"flat", "gouraud", "phong"});
  if (a.verb == "shadows") one_of({"on", "off"});
  if (a.verb == "tonemap") one_of({"clamp", "aces"});
  if (a.verb == "split") one_of({"off", "raster", "whitted", "direct", "path"});
  if (a.verb == "show") one_of({"image", "luminance", "difference"});
  if (a.verb == "spp" && !(number(0) >= 1)) throw std::invalid_argument("spp: at least 1");
  if (a.verb == "wait") return s.complete();
  if (a.verb == "sleep") {
    if (!s.sleep_until) s.sleep_until = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(number(0)));
    if (std::chrono::steady_clock::now() < *s.sleep_until) return false;
    s.sleep_until.reset();
    return true;
  }
  if (a.verb == "quit") quit = true;
  else if (a.verb == "save") {
    if (!s.frame) return false;
    WriteOptions o;
    o.exposure_stops = s.exposure, o.tone_curve = s.curve;
    write_image(s.frame->film, w0, o);
  } else if (a.verb == "screenshot") {
    screenshot(window, w0);
  } else if (a.verb == "exposure") {
    s.exposure = number(0), s.reshow = true;
  } else if (a.verb == "tonemap") {
    s.curve = tone_curve_named(w0).value_or(ToneCurve::kClamp), s.reshow = true;
  } else if (a.verb == "show") {
    s.look = w0 == "luminance" ? Session::Look::kLuminance : w0 == "difference" ? Session::Look::kDifference : Session::Look::kImage;
    s.reshow = true;
  } else if (a.verb == "reference") {
    if (!s.frame) return false;
    s.reference = s.composed();
  } else if (a.verb == "wipe") {
    s.wipe = std::clamp(number(0), 0.0f, 1.0f), s.reshow = true;
  } else {
    if (a.verb == "split") {
      s.split = w0 != "off";
      s.other_view.mode = live::mode_named(w0).value_or(live::Mode::kRaster);  // "off" keeps raster, as before
      s.other_view.shading = s.view.shading;
      s.reshow = true;
    }
    if (a.verb == "renderer") {
      s.view.mode = *live::mode_named(w0);  // one_of checked it
    } else if (a.verb == "shading") {
      s.view.shading = *shading_mode_named(w0);  // one_of checked it
    } else if (a.verb == "shadows") {
      s.view.shadows = w0 == "on";
    } else if (a.verb == "spp") {
      s.view.spp = std::uint32_t(std::stoul(w0));
    } else if (a.verb == "orbit") {
      s.scene.camera = live::orbit(s.scene.camera, radians(number(0)), radians(number(1)));
    } else if (a.verb == "dolly") {
      s.scene.camera = live::dolly(s.scene.camera, number(0));
    } else if (a.verb == "pan") {
      s.scene.camera = live::pan(s.scene.camera, number(0), number(1));
    } else if (a.verb == "albedo") {
      for (Material& m : s.scene.materials)
        if (Lambert* l = std::get_if<Lambert>(&m.bsdf); l && m.name == w0) l->reflectance = Rgb(number(1), number(2), number(3)), s.edited = true;
    }
    s.submit();
  }
  return true;
}

// The controls; true when the render must start again.
bool controls(Session& s, int image_width) {
  bool changed = false;
  ImGui::SetNextWindowPos(ImVec2(float(image_width), 0));
  ImGui::SetNextWindowSize(ImVec2(float(kPanelWidth), ImGui::GetIO().DisplaySize.y));
  ImGui::Begin("Radiant", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  int choice = choice_of(s.view);
  const char* labels[std::size(kChoices)];
  for (std::size_t i = 0; i < std::size(kChoices); ++i) labels[i] = kChoices[i].label;
  if (ImGui::Combo("renderer", &choice, labels, int(std::size(kChoices)))) {
    s.view.mode = kChoices[choice].mode, s.view.shading = kChoices[choice].shading;
    changed = true;
  }
  if (s.view.mode == live::Mode::kRaster) changed |= ImGui::Checkbox("shadow maps", &s.view.shadows);
  else {
    int spp = int(s.view.spp);
    if (ImGui::SliderInt("spp", &spp, 1, 4096, "%d", ImGuiSliderFlags_Logarithmic)) s.view.spp = std::uint32_t(spp), changed = true;
  }
  float fov = s.scene.camera.vfov * 180 / kPi;
  if (ImGui::SliderFloat("field of view", &fov, 5, 120, "%.0f deg")) s.scene.camera.vfov = radians(fov), changed = true;
  if (ImGui::Button("reset camera")) s.scene.camera = s.home, changed = true;
  ImGui::Separator();
  s.reshow |= ImGui::SliderFloat("exposure", &s.exposure, -8, 8, "%.1f EV");
  int curve = s.curve == ToneCurve::kAcesFitted ? 1 : 0;
  const char* curves[] = {"clamp", "ACES fitted"};
  if (ImGui::Combo("tone curve", &curve, curves, 2)) s.curve = curve ? ToneCurve::kAcesFitted : ToneCurve::kClamp, s.reshow = true;
  ImGui::Separator();
  // Teaching views.
  if (ImGui::Checkbox("split with", &s.split)) changed = true, s.reshow = true;
  ImGui::SameLine();
  int other = choice_of(s.other_view);
  if (ImGui::Combo("##other", &other, labels, int(std::size(kChoices))))
    s.other_view.mode = kChoices[other].mode, s.other_view.shading = kChoices[other].shading, changed = s.split;
  if (s.split) s.reshow |= ImGui::SliderFloat("wipe", &s.wipe, 0, 1, "%.2f");
  int look = int(s.look);
  const char* looks[] = {"image", "false-colour luminance", "difference to reference"};
  if (ImGui::Combo("show", &look, looks, 3)) s.look = Session::Look(look), s.reshow = true;
  if (ImGui::Button("set reference") && s.frame) s.reference = s.composed(), s.reshow = true;
  if (s.look == Session::Look::kLuminance) ImGui::Text("blue %.3g ... green %.3g ... red %.3g", kLuminanceLow, std::sqrt(kLuminanceLow * kLuminanceHigh), kLuminanceHigh);
  if (s.look == Session::Look::kDifference) ImGui::Text(s.reference ? "blue: equal, red: the largest difference" : "no reference set");
  ImGui::Separator();
  if (ImGui::CollapsingHeader("materials", ImGuiTreeNodeFlags_DefaultOpen))
    for (Material& m : s.scene.materials) {
      const std::string name = m.name.empty() ? "(unnamed)" : m.name;
      bool edit = false;
      ImGui::PushID(&m);
      if (Lambert* l = std::get_if<Lambert>(&m.bsdf)) {
        edit |= ImGui::ColorEdit3(name.c_str(), &l->reflectance.r, ImGuiColorEditFlags_Float);
      } else if (Phong* p = std::get_if<Phong>(&m.bsdf)) {  // kd + ks <= 1 keeps it energy-conserving
        ImGui::Text("%s (Phong)", name.c_str());
        edit |= ImGui::ColorEdit3("kd", &p->kd.r, ImGuiColorEditFlags_Float);
        edit |= ImGui::ColorEdit3("ks", &p->ks.r, ImGuiColorEditFlags_Float);
        edit |= ImGui::SliderFloat("exponent", &p->exponent, 1, 10000, "%.0f", ImGuiSliderFlags_Logarithmic);
        p->ks = Rgb(std::min(p->ks.r, 1 - p->kd.r), std::min(p->ks.g, 1 - p->kd.g), std::min(p->ks.b, 1 - p->kd.b));
      } else if (Glossy* g = std::get_if<Glossy>(&m.bsdf)) {
        ImGui::Text("%s (fuzzy mirror)", name.c_str());
        edit |= ImGui::SliderFloat("roughness", &g->roughness, 0, 1);
      }
      ImGui::PopID();
      if (edit) changed = s.edited = true;
    }
  ImGui::Separator();
  if (!s.reload_error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", s.reload_error.c_str());
  if (const auto failed = s.engine.failure())
    ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "render failed: %s", failed->message.c_str());
  if (s.frame) {
    ImGui::Text("%d x %d, %s", s.frame->film.width(), s.frame->film.height(), kChoices[choice_of(s.view)].label);
    if (s.frame->spp > 0) ImGui::Text("%u spp in %.2f s%s", s.frame->spp, s.frame->seconds, s.engine.busy() ? ", refining" : "");
    else ImGui::Text("frame in %.1f ms", s.frame->seconds * 1000);
    // The pixel under the cursor.
    const ImVec2 m = ImGui::GetIO().MousePos;
    const int x = int(m.x), y = int(m.y);
    if (x >= 0 && y >= 0 && x < s.frame->film.width() && y < s.frame->film.height()) {
      const Rgb p = s.frame->film.at(x, y);
      ImGui::Text("pixel (%d, %d): radiance %.4g %.4g %.4g", x, y, p.r, p.g, p.b);
      ImGui::Text("luminance %.4g", p.luminance());
    }
  }
  ImGui::Text("drag: orbit, right-drag: pan, wheel: dolly");
  ImGui::End();
  return changed;
}

}  // namespace

int run_viewer(Scene scene, const ViewerOptions& options) {
  const std::vector<ViewAction> script = options.script.empty() ? std::vector<ViewAction>() : read_view_script(options.script);
  if (!glfwInit()) throw std::runtime_error("cannot open a window: no display (is DISPLAY set?)");
  const int image_w = options.view.width, image_h = options.view.height;
  GLFWwindow* window = glfwCreateWindow(image_w + kPanelWidth, std::max(image_h, 560), ("radiant view " + options.title).c_str(), nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    throw std::runtime_error("cannot open a window (no OpenGL on this display?)");
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(1);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
  // Input marks the next few frames to be drawn (ImGui settles hover and focus over a frame or
  // two); with none, and no new image, the window is not redrawn at all: drawing it with Mesa's
  // software OpenGL would take a core from the render threads. ImGui's handlers chain to these.
  glfwSetCursorPosCallback(window, [](GLFWwindow*, double, double) { g_input_frames = 3; });
  glfwSetMouseButtonCallback(window, [](GLFWwindow*, int, int, int) { g_input_frames = 3; });
  glfwSetScrollCallback(window, [](GLFWwindow*, double, double) { g_input_frames = 3; });
  glfwSetKeyCallback(window, [](GLFWwindow*, int, int, int, int) { g_input_frames = 3; });
  glfwSetCharCallback(window, [](GLFWwindow*, unsigned) { g_input_frames = 3; });
  glfwSetWindowRefreshCallback(window, [](GLFWwindow*) { g_input_frames = 3; });
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL2_Init();
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);  // 1:1, pixel for pixel
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

  auto session = std::make_unique<Session>();
  Session& s = *session;
  s.scene = std::move(scene);
  s.scene.camera = with_pivot(s.scene.camera, s.scene);
  s.home = s.scene.camera;
  s.view = options.view;
  s.exposure = options.exposure;
  s.curve = options.tone_curve;
  s.submit();
  std::size_t next = 0;
  bool quit = false;
  // The scene file's last change, looked at twice a second.
  std::error_code ignored;
  auto modified = options.scene_file.empty() ? std::filesystem::file_time_type() : std::filesystem::last_write_time(options.scene_file, ignored);
  auto looked = std::chrono::steady_clock::now();
  double last_x = 0, last_y = 0;
  glfwGetCursorPos(window, &last_x, &last_y);
  while (!quit && !glfwWindowShouldClose(window)) {
    // Idle without spinning (a script too: drawing the window costs the render threads a core);
    // frames arrive by polling.
    glfwWaitEventsTimeout(script.empty() ? 1.0 / 60 : 1.0 / 500);
    if (auto f = s.engine.latest_after(s.frame ? s.frame->generation : 0, s.frame ? s.frame->spp : 0)) s.frame = std::move(f), s.reshow = true;
    bool draw = s.reshow || g_input_frames > 0 || (next < script.size() && script[next].verb == "screenshot");
    if (!options.scene_file.empty() && std::chrono::steady_clock::now() - looked > std::chrono::milliseconds(500)) {
      looked = std::chrono::steady_clock::now();
      std::error_code error;
      const auto now = std::filesystem::last_write_time(options.scene_file, error);
      if (!error && now != modified) {
        modified = now;
        try {
          const Camera camera = s.scene.camera;
          s.scene = options.reload(options.scene_file);
          s.scene.camera = camera;
          s.reload_error.clear();
          s.edited = true;
          s.submit();
        } catch (const std::exception& e) {
          s.reload_error = std::string("not reloaded: ") + e.what();  // the last good scene stays
        }
      }
    }
    if (s.split)
      if (auto f = s.other.latest_after(s.other_frame ? s.other_frame->generation : 0, s.other_frame ? s.other_frame->spp : 0))
        s.other_frame = std::move(f), s.reshow = draw = true;
    if (s.reshow && s.frame) {
      const Film shown = s.composed();
      const bool against = s.look == Session::Look::kDifference && s.reference && s.reference->width() == shown.width() &&
                           s.reference->height() == shown.height();
      const std::vector<std::uint8_t> bytes =
          s.look == Session::Look::kLuminance ? encode_srgb8(false_colour_luminance(shown, kLuminanceLow, kLuminanceHigh))
          : against                           ? encode_srgb8(false_colour_difference(shown, *s.reference))
                                              : display_bytes(shown, s.exposure, s.curve);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glBindTexture(GL_TEXTURE_2D, texture);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, s.frame->film.width(), s.frame->film.height(), 0, GL_RGB, GL_UNSIGNED_BYTE, bytes.data());
      s.reshow = false;
    }
    if (s.reshow) draw = true;  // a changed display setting (exposure) without a frame yet
    if (draw) {
    g_input_frames = std::max(0, g_input_frames - 1);
    ImGui_ImplOpenGL2_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const bool script_running = !script.empty();
    bool changed = controls(s, image_w);
    // The mouse moves the camera where the controls do not take it.
    const ImGuiIO& io = ImGui::GetIO();
    double mx = 0, my = 0;
    glfwGetCursorPos(window, &mx, &my);
    if (!io.WantCaptureMouse) {
      const float dx = float(mx - last_x), dy = float(my - last_y);
      if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS && (dx != 0 || dy != 0))
        s.scene.camera = live::orbit(s.scene.camera, radians(-0.3f * dx), radians(0.3f * dy)), changed = true;
      if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS && (dx != 0 || dy != 0))
        s.scene.camera = live::pan(s.scene.camera, -dx / float(image_h), dy / float(image_h)), changed = true;
      if (io.MouseWheel != 0) s.scene.camera = live::dolly(s.scene.camera, 0.1f * io.MouseWheel), changed = true;
    }
    last_x = mx, last_y = my;
    if (changed) s.submit();
    if (s.frame) {
      // The image at the top left, one texel a pixel, under the controls' window.
      ImGui::GetBackgroundDrawList()->AddImage(reinterpret_cast<ImTextureID>(std::uintptr_t(texture)), ImVec2(0, 0),
                                               ImVec2(float(s.frame->film.width()), float(s.frame->film.height())));
      if (s.split && !script_running) {  // the wipe's line (not in scripted screenshots, which compare pixels)
        const float x = float(int(s.wipe * float(s.frame->film.width())));
        ImGui::GetBackgroundDrawList()->AddLine(ImVec2(x, 0), ImVec2(x, float(s.frame->film.height())), IM_COL32(255, 255, 255, 160));
      }
    }
    ImGui::Render();
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(window, &fw, &fh);
    glViewport(0, 0, fw, fh);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
    }
    // A scripted action sees the frame just drawn (a screenshot reads it back).
    if (next < script.size()) {
      try {
        if (perform(s, script[next], window, quit)) ++next;
      } catch (const std::exception& e) {
        throw std::runtime_error(options.script + ":" + std::to_string(script[next].line) + ": " + e.what());
      }
    } else if (!options.script.empty()) {
      quit = true;
    }
    if (draw) glfwSwapBuffers(window);
  }
  session.reset();  // the worker stops before the window goes
  glDeleteTextures(1, &texture);
  ImGui_ImplOpenGL2_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return 0;
}

}  // namespace radiant::app
