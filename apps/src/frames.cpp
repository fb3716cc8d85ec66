// Frame dumping for `collbing run --frames`: a snapshot of the simulation every K turns,
// rendered off-screen and written as PNG by the render library's worker thread. Building the
// snapshot only reads the simulation, so a run with frames is the same run as one without.
#include <CLI/CLI.hpp>

#include <cmath>
#include <filesystem>

#include "application.h"
#include "collbing/physics/geometry.h"
#include "commands.h"

#if COLLBING_HAVE_RENDER
#include "collbing/render/frame_recorder.h"
#include "collbing/render/frames.h"
#include "collbing/render/renderer.h"
#include "collbing/render/scene.h"
#include "scene_description.h"
#endif

namespace collbing::app {

void addFrameOptions(CLI::App& run, FrameOptions& o) {
  run.add_option("--frames", o.dir, "write PNG frames of the run into DIR (created if needed)");
  run.add_option("--frame-every", o.every, "a frame every K turns (default 10)")
      ->check(CLI::PositiveNumber);
  run.add_option("--frame-size", o.size, "frame size WxH in pixels (default 800x800)");
  run.add_flag("--draw-sonar", o.draw_sonar, "draw sonar rays");
  run.add_option("--video", o.video, "assemble the frames into FILE.mp4 or FILE.gif (ffmpeg)");
}

#if COLLBING_HAVE_RENDER

namespace {

class OsMesaFrames final : public FrameRecorder {
 public:
  OsMesaFrames(const Scenario& scenario, const FrameOptions& options,
               std::unique_ptr<render::Renderer> renderer)
      : scenario_(scenario),
        options_(options),
        application_(detail::makeApplication(scenario.application)),
        description_(describe(application_->appearance())),
        recorder_(std::move(renderer), options.dir) {
    for (const auto& t : application_->appearance().agent_types) {
      type_names_.push_back(t.type);
    }
  }

  /// The index in description_.agent_types of the agent type named `type` (0 for a type the
  /// application's appearance does not list: drawn as its first).
  std::uint8_t typeIndex(const std::string& type) const {
    for (std::size_t i = 0; i < type_names_.size(); ++i) {
      if (type_names_[i] == type) {
        return static_cast<std::uint8_t>(i);
      }
    }
    return 0;
  }

  /// The snapshot of `sim` as a renderer sees it.
  render::Scene snapshot(const Simulation& sim) const {
    const auto& env = scenario_.environment;
    const auto& world = sim.world();
    render::Scene s;
    s.arena_width = env.arena_width;
    s.arena_height = env.arena_height;
    s.wall_thickness = env.wall_thickness;
    s.obstacles = env.obstacles;
    for (const auto& st : application_->structures(env)) {
      s.structures.push_back({st.label, st.def});
    }
    for (auto b : world.blocks()) {
      render::SceneBlock sb;
      sb.position = world.blockPosition(b);
      sb.angle = world.blockAngle(b);
      sb.size = env.block_settings.size;
      sb.kind = world.objectKind(b).value;
      sb.identified = world.identified(b);
      sb.held = world.holder(b).has_value();
      s.blocks.push_back(sb);
    }
    for (const auto& r : sim.robots()) {
      render::SceneRobot sr;
      sr.name = r.name;
      sr.type = typeIndex(r.type);
      sr.position = world.robotPosition(r.id);
      sr.heading = world.robotHeading(r.id);
      sr.radius = env.robots.radius;
      sr.failed = r.failed;
      sr.task =
          r.task.empty() ? std::string() : r.task + (r.phase.empty() ? "" : " (" + r.phase + ")");
      if (options_.draw_sonar && !r.failed) {
        const int rays = scenario_.agents.sensors.sonar_rays;
        for (int i = 0; i < rays; ++i) {
          const double a = 2.0 * M_PI * i / rays;
          const auto hit = world.castRay(sr.position, physics::unitAt(a),
                                         scenario_.agents.sensors.sonar_range, r.id);
          sr.sonar.push_back({sr.position, hit.point});
        }
      }
      s.robots.push_back(std::move(sr));
    }
    for (const auto& d : sim.deliveries()) {
      s.messages.push_back({world.robotPosition(d.from), world.robotPosition(d.to), d.lost});
    }
    s.caption.turn = sim.turn();
    s.caption.sim_seconds = static_cast<double>(sim.turn()) * env.physics.turn_seconds;
    s.caption.tasks_achieved = sim.tasksAchieved();
    s.caption.placed = sim.itemsDone();
    s.caption.total = static_cast<int>(world.blockCount());
    s.description = description_;
    return s;
  }

  void afterTurn(const Simulation& sim) {
    if (failed_ || (sim.turn() % options_.every != 0 && !sim.finished())) {
      return;
    }
    if (!recorder_.submit(sim.turn(), snapshot(sim))) {
      failed_ = true;
    }
    ++frames_;
  }

  std::string finish() {
    std::string error;
    std::string note;
    for (const auto& w : recorder_.takeWarnings()) {
      note += "frames: " + w + "\n";
    }
    if (!recorder_.finish(&error)) {
      return note + "frames: " + error;
    }
    note += "frames: " + std::to_string(frames_) + " PNG frames in " + options_.dir;
    if (!options_.video.empty()) {
      const auto v = render::assembleVideo(options_.dir, options_.video, 30);
      note += "\nvideo: " + v.message;
    }
    return note;
  }

 private:
  const Scenario& scenario_;
  FrameOptions options_;
  std::unique_ptr<detail::Application> application_;
  render::SceneDescription description_;  // the application's words and colours, every frame
  std::vector<std::string> type_names_;   // by index of description_.agent_types
  render::FrameRecorder recorder_;
  int frames_ = 0;
  bool failed_ = false;
};

}  // namespace

std::unique_ptr<FrameRecorder> attachFrames(Simulation& sim, const Scenario& scenario,
                                            const FrameOptions& o, std::string* error) {
  if (o.dir.empty()) {
    if (!o.video.empty()) {
      *error = "--video needs --frames DIR (the frames the video is made of)";
    }
    return nullptr;
  }
  int w = 0, h = 0;
  char x = 0;
  char rest = 0;
  if (std::sscanf(o.size.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X') ||
      w < 64 || h < 64 || w > 8192 || h > 8192) {
    *error = "--frame-size '" + o.size + "': expected WxH, each from 64 to 8192 pixels";
    return nullptr;
  }
  std::error_code ec;
  std::filesystem::create_directories(o.dir, ec);
  if (ec || !std::filesystem::is_directory(o.dir)) {
    *error = "--frames '" + o.dir + "': cannot create the directory" +
             (ec ? " (" + ec.message() + ")" : std::string());
    return nullptr;
  }
  render::RenderOptions ro;
  ro.draw_sonar = o.draw_sonar;
  std::string render_error;
  auto renderer = render::makeOsMesaRenderer(w, h, ro, &render_error);
  if (!renderer) {
    *error = "--frames: " + render_error;
    return nullptr;
  }
  auto frames = std::make_unique<OsMesaFrames>(scenario, o, std::move(renderer));
  OsMesaFrames* f = frames.get();
  sim.recordDeliveries(true);  // the frames draw each turn's messages
  sim.setAfterTurn([f](const Simulation& s) { f->afterTurn(s); });
  f->afterTurn(sim);  // the first frame: the scene before turn 1
  return frames;
}

std::string finishFrames(FrameRecorder& recorder, const FrameOptions&) {
  return static_cast<OsMesaFrames&>(recorder).finish();
}

#else

std::unique_ptr<FrameRecorder> attachFrames(Simulation&, const Scenario&, const FrameOptions& o,
                                            std::string* error) {
  if (!o.dir.empty() || !o.video.empty()) {
    *error = "--frames: this collbing was built without the renderer (COLLBING_BUILD_RENDER)";
  }
  return nullptr;
}

std::string finishFrames(FrameRecorder&, const FrameOptions&) {
  return {};
}

#endif

}  // namespace collbing::app
